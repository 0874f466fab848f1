// Round-trip statistics from one client's TIMING messages, reported in DB_QOS (spec §7.7):
// latency = DB local time at receipt minus the client's send time, in milliseconds.
#pragma once

#include <array>
#include <cstddef>
#include <string>

namespace moos::db {

class TimingStats {
 public:
  void add(double latency_ms);
  // "<recent>:<max>:<min>:<avg>"; recent (mean of the last five) and avg stay 0 until five
  // samples exist, and a client without samples reads 0:0:1e+09:0 like in the original.
  std::string format() const;

 private:
  static constexpr size_t kRecent = 5;
  std::array<double, kRecent> recent_{};
  size_t count_ = 0;
  double sum_ = 0;
  double max_ = 0;
  double min_ = 1e9;
};

}  // namespace moos::db
