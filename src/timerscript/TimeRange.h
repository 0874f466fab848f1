// A value given either exactly ("5") or as an interval to draw from uniformly ("20:120"):
// event times, delay_start, delay_reset and time_warp all take this form (guide 48.2.2, 48.5).
#pragma once

#include <optional>
#include <random>
#include <string>

struct TimeRange {
  double low = 0;
  double high = 0;

  // nullopt unless "<v>" or "<lo>:<hi>" with lo <= hi (the caller checks its own bounds).
  static std::optional<TimeRange> parse(const std::string& text);

  bool isRange() const { return low != high; }
  double sample(std::mt19937& rng) const;
  // "5" or "[10,60]", as the appcast shows ranges.
  std::string text() const;
};
