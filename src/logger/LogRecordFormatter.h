// Turns a received message into its .alog line (essentials.md §4.5, §4.6): the time relative
// to LOGSTART, the variable, the source column (with `:aux` and `@community` when asked
// for), and the value — a double in fixed point, a string raw, a binary payload as a
// reference into the .blog that holds its bytes.
#pragma once

#include <cstdint>
#include <string>

#include "MOOSMsg.h"

struct LogRecordOptions {
  double log_start = 0;         // MOOS time the time column counts from
  int double_precision = 5;     // decimals of double values
  bool log_aux_src = false;     // source column gains ":<aux source>" when there is one
  bool mark_externals = false;  // ... and "@<community>" for mail from another community
  std::string community;        // this community, for mark_externals
  bool mark_data_type = false;  // values get a "D:" or "S:" prefix
};

class LogRecordFormatter {
 public:
  explicit LogRecordFormatter(LogRecordOptions options) : options_(std::move(options)) {}
  const LogRecordOptions& options() const { return options_; }
  // The DB names the community only once connected.
  void setCommunity(const std::string& community) { options_.community = community; }

  // The source column of `msg`.
  const std::string& sourceColumn(const CMOOSMsg& msg) const;

  // Appends the line of a double or string message.
  void appendEntry(std::string& out, const CMOOSMsg& msg) const;

  // For a binary message: appends the payload line (prefix, bytes, LF) to `blog` and the
  // line referring to it to `alog`. `blog_size` is the .blog's length so far (offsets are
  // absolute in the file) and is advanced; `blog_name` is the .blog's file name.
  void appendBinaryEntry(std::string& alog, std::string& blog, uint64_t& blog_size,
                         const std::string& blog_name, const CMOOSMsg& msg) const;

 private:
  LogRecordOptions options_;
  mutable std::string source_;  // reused so that formatting a line allocates nothing
};
