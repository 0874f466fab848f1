// alogsplit's logic: one .klog per variable in a new directory, plus summary.klog, so a
// viewer can load one variable without reading the whole log. A .klog holds that variable's
// lines exactly as logged, without the header (as the original writes them); entries
// stamped before the log's start are left out. BHV_IPF is split per behavior, and
// "detached" variables per field of their comma-separated values.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <map>
#include <set>
#include <string>

class AlogReader;

struct SplitOptions {
  std::string dir;  // created; must not exist yet
  size_t max_open_files = 125;
  // --detached=VAR[:key...]: VAR -> keys (empty: every key found)
  std::map<std::string, std::set<std::string>> detached;
};

// Parses one --detached value into `options`; false if it names no variable.
bool addDetachedSpec(const std::string& spec, SplitOptions& options);

// The split directory for an input file: "dir/file.alog" -> "dir/file_alvtmp".
std::string defaultSplitDir(const std::string& alog_path);

class AlogSplitter {
 public:
  explicit AlogSplitter(SplitOptions options) : options_(std::move(options)) {}
  // False (with `error`) if the directory cannot be created or a file written. With
  // `verbose`, reports what it does as the original's --verbose does.
  bool run(AlogReader& reader, std::string& error, std::ostream* verbose = nullptr);
  size_t filesWritten() const { return files_written_; }

 private:
  SplitOptions options_;
  size_t files_written_ = 0;
};
