// When two posted values count as the same: text parts equal, and each number they contain
// within a tolerance (absolute, or a percentage of the larger magnitude). "151.565,-44.17"
// and "151.2,-44" are the same within 0.5; "true" and "false" never are.
#pragma once

#include <string>
#include <string_view>

struct ValueTolerance {
  double abs = 0;  // |a - b| <= abs ...
  double pct = 0;  // ... or |a - b| <= pct / 100 * max(|a|, |b|)

  bool numbersMatch(double a, double b) const;
  bool valuesMatch(std::string_view a, std::string_view b) const;
  // "0.5" (absolute) or "3%" (relative); false if neither.
  bool parse(const std::string& text);
  std::string describe() const;  // "0.5", "3%"
};
