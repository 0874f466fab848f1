#include "ProgressBar.h"

#include <cstdio>

std::string progressLine(const MatrixProgress& p, int width) {
  const int filled = p.total > 0 ? p.done * width / p.total : 0;
  std::string bar(static_cast<size_t>(filled), '#');
  bar.resize(static_cast<size_t>(width), '.');
  const int s = static_cast<int>(p.elapsed);
  char buf[160];
  std::snprintf(buf, sizeof buf, "[%s] %d/%d  pass %d  fail %d  running %d  %02d:%02d", bar.c_str(),
                p.done, p.total, p.pass, p.fail, p.running, s / 60, s % 60);
  return buf;
}
