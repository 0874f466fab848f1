#include "TimingStats.h"

#include <algorithm>
#include <cstdio>

namespace moos::db {

void TimingStats::add(double latency_ms) {
  recent_[count_ % kRecent] = latency_ms;
  ++count_;
  sum_ += latency_ms;
  max_ = std::max(max_, latency_ms);
  min_ = std::min(min_, latency_ms);
}

std::string TimingStats::format() const {
  double recent = 0, avg = 0;
  if (count_ >= kRecent) {
    for (double v : recent_) recent += v;
    recent /= kRecent;
    avg = sum_ / static_cast<double>(count_);
  }
  char buf[128];
  std::snprintf(buf, sizeof(buf), "%g:%g:%g:%g", recent, max_, min_, avg);
  return buf;
}

}  // namespace moos::db
