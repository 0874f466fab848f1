// alogcat's logic: join logs of one vehicle recorded in separate sessions into one log.
// Files are put in chronological order (LOGSTART plus first entry time); the earliest header
// is kept and later files' times are shifted onto its clock. Overlapping sessions cannot be
// joined and are refused.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

class OutputBuffer;

struct AlogSpan {
  std::string path;
  double log_start = 0;
  double first = 0;  // earliest non-negative entry time
  double last = 0;   // latest entry time
  bool has_entries = false;
};

class AlogCatenator {
 public:
  // Reads every file once to learn its LOGSTART and time span; false (with `error`) if a
  // file is unreadable, damaged, lacks LOGSTART, or two sessions overlap.
  bool precheck(const std::vector<std::string>& files, std::string& error);
  // Writes the joined log; `progress` gets "Processing file: X" lines when non-null.
  bool write(OutputBuffer& out, std::ostream* progress, std::string& error) const;
  const std::vector<AlogSpan>& spans() const { return spans_; }

 private:
  std::vector<AlogSpan> spans_;
};
