#include "XYAverager.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <ostream>
#include <sstream>
#include <vector>

#include "AlogNumber.h"
#include "MBUtils.h"
#include "TextPadding.h"

namespace {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::string_view nextToken(std::string_view& s) {
  size_t i = 0;
  while (i < s.size() && isBlank(s[i])) ++i;
  size_t j = i;
  while (j < s.size() && !isBlank(s[j])) ++j;
  std::string_view token = s.substr(i, j - i);
  s.remove_prefix(j);
  return token;
}

}  // namespace

bool XYAverager::addLine(std::string_view line) {
  const std::string_view xs = nextToken(line);
  if (xs.empty()) return true;
  const std::string_view ys = nextToken(line);
  double x = 0, y = 0;
  if (!parseAlogNumber(xs, x) || !parseAlogNumber(ys, y) || !nextToken(line).empty()) return false;
  Stats& s = by_x_[x];
  if (s.n == 0) s.min = s.max = y;
  s.min = std::min(s.min, y);
  s.max = std::max(s.max, y);
  ++s.n;
  const double delta = y - s.mean;
  s.mean += delta / static_cast<double>(s.n);
  s.m2 += delta * (y - s.mean);
  return true;
}

void XYAverager::print(std::ostream& os, bool padded, bool spread) const {
  auto text = [&](double v) {
    if (padded) return doubleToStringX(v, 6);
    std::ostringstream out;
    out << v;
    return out.str();
  };
  std::vector<std::array<std::string, 5>> rows;
  for (const auto& [x, s] : by_x_) {
    const double stdev = std::sqrt(s.m2 / static_cast<double>(s.n));
    if (spread) {
      rows.push_back(
          {text(x), text(s.mean), text(s.mean - s.min), text(s.max - s.mean), text(stdev)});
    } else {
      rows.push_back({text(x), text(s.mean), text(s.min), text(s.max), text(stdev)});
    }
  }
  std::array<size_t, 5> width{};
  for (const auto& r : rows) {
    for (size_t c = 0; c < r.size(); ++c) width[c] = std::max(width[c], r[c].size());
  }
  for (const auto& r : rows) {
    for (size_t c = 0; c < r.size(); ++c) {
      if (c > 0) os << (padded ? "  " : " ");
      os << (padded ? padRight(r[c], width[c]) : r[c]);
    }
    os << "\n";
  }
}
