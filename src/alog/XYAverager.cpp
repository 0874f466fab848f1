#include "XYAverager.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <ostream>
#include <vector>

#include "AlogNumber.h"
#include "MBUtils.h"
#include "NumberFormat.h"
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
  if (s.n == 0) {
    s.x_text = xs;
    s.min = s.max = y;
    s.min_text = s.max_text = ys;
  }
  if (y < s.min) {
    s.min = y;
    s.min_text = ys;
  }
  if (y > s.max) {
    s.max = y;
    s.max_text = ys;
  }
  ++s.n;
  const double delta = y - s.mean;
  s.mean += delta / static_cast<double>(s.n);
  s.m2 += delta * (y - s.mean);
  return true;
}

void XYAverager::print(std::ostream& os, bool padded) const {
  std::vector<std::array<std::string, 5>> rows;
  for (const auto& [x, s] : by_x_) {
    const double stdev = std::sqrt(s.m2 / static_cast<double>(s.n));
    rows.push_back(
        {s.x_text, doubleToString(s.mean, 6), s.min_text, s.max_text, doubleToString(stdev, 6)});
  }
  std::array<size_t, 5> width{};
  for (const auto& r : rows) {
    for (size_t c = 0; c < r.size(); ++c) width[c] = std::max(width[c], r[c].size());
  }
  for (const auto& r : rows) {
    for (size_t c = 0; c < r.size(); ++c) {
      if (c > 0) os << ' ';
      os << (padded && c + 1 < r.size() ? padRight(r[c], width[c]) : r[c]);
    }
    os << "\n";
  }
}
