#include "ReportScreen.h"

#include <unistd.h>

ReportScreen::ReportScreen(std::FILE* out) : out_(out), terminal_(isatty(fileno(out)) == 1) {}

bool ReportScreen::intervalPassed(double interval, double now_real) const {
  return last_write_ < 0 || now_real - last_write_ >= interval;
}

void ReportScreen::write(const std::string& report, double now_real) {
  std::fputs(terminal_ ? "\033[2J\033[H" : "\n", out_);
  std::fputs(report.c_str(), out_);
  std::fflush(out_);
  last_write_ = now_real;
  ++written_;
}
