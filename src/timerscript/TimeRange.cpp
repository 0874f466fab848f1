#include "TimeRange.h"

#include "MBUtils.h"

std::optional<TimeRange> TimeRange::parse(const std::string& text) {
  std::string rest = stripBlankEnds(text);
  const std::string first = biteStringX(rest, ':');
  TimeRange range;
  if (!isNumber(first, false) || !setDoubleOnString(range.low, first)) return std::nullopt;
  range.high = range.low;
  if (!rest.empty() && (!isNumber(rest, false) || !setDoubleOnString(range.high, rest)))
    return std::nullopt;
  if (range.low > range.high) return std::nullopt;
  return range;
}

double TimeRange::sample(std::mt19937& rng) const {
  if (!isRange()) return low;
  return std::uniform_real_distribution<double>(low, high)(rng);
}

std::string TimeRange::text() const {
  if (!isRange()) return doubleToStringX(low, 3);
  return "[" + doubleToStringX(low, 3) + "," + doubleToStringX(high, 3) + "]";
}
