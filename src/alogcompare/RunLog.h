// One run's .alog, read once for a comparison: the posts of the variables the comparison
// looks at, in time order, and the name of every variable the run posted.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "NamePattern.h"

struct LogPost {
  double time = 0;  // the log's time column: seconds since that run's pLogger started
  std::string var;
  std::string app;    // the posting process, without the source's ":aux" parts
  std::string value;  // trailing blanks removed
};

class RunLog {
 public:
  // Reads `path` (.alog, or whatever AlogReader reads), keeping the posts of variables that
  // `keep` matches. False with `error` set if the file cannot be opened or read.
  bool read(const std::string& path, const NamePatternList& keep, std::string& error);

  const std::string& path() const { return m_path; }
  // Sorted by time (stable); a line repeated with the same time and value, as the
  // original's pLogger writes when it re-registers, is kept once.
  const std::vector<LogPost>& posts() const { return m_posts; }
  const std::set<std::string>& variables() const { return m_variables; }
  // Lines that were no log entry (skipped), e.g. a last line cut short.
  uint64_t badLines() const { return m_bad_lines; }
  // The time of the first post of `var` with exactly `value` at or after `from`.
  std::optional<double> firstPost(const std::string& var, const std::string& value,
                                  double from = -std::numeric_limits<double>::infinity()) const;

 private:
  std::string m_path;
  std::vector<LogPost> m_posts;
  std::set<std::string> m_variables;
  uint64_t m_bad_lines = 0;
};
