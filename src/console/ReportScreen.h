// Where a terminal viewer's reports go (uXMS, uMAC, uHelmScope, uTermCommand). On a terminal
// each report replaces the last (screen cleared, cursor home); into a pipe or a file reports
// follow one another, each after a blank line, so a script or a test reads them in order. It
// also paces them: a viewer asks intervalPassed() before drawing again, so a busy DB cannot
// make it redraw faster than a person can read (term_report_interval, 0.6 s of real time by
// default).
#pragma once

#include <cstdio>
#include <string>

class ReportScreen {
 public:
  explicit ReportScreen(std::FILE* out = stdout);

  bool isTerminal() const { return terminal_; }
  // True if no report was written yet or at least `interval` real seconds have passed
  // since the last one.
  bool intervalPassed(double interval, double now_real) const;
  void write(const std::string& report, double now_real);
  unsigned written() const { return written_; }

 private:
  std::FILE* out_;
  bool terminal_ = false;
  double last_write_ = -1;
  unsigned written_ = 0;
};
