// The one reading of a number shared by the alog library and tools, inline so that the
// time column of every line is parsed without a call.
#pragma once

#include <charconv>
#include <cmath>
#include <cstdint>
#include <string_view>

namespace alog_number_detail {

// Time columns look like "-12.34567". For such text (at most 15 digits), integer digits
// over a power of ten is one correctly rounded IEEE division, so the result equals what
// from_chars gives, several times faster: this is the hottest path of every tool.
[[gnu::always_inline]] inline bool parsePlainDecimal(std::string_view s, double& out) {
  static constexpr double kPow10[] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                      1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
  size_t i = 0;
  const bool negative = !s.empty() && s[0] == '-';
  if (negative) ++i;
  uint64_t digits = 0;
  int count = 0, decimals = -1;
  for (; i < s.size(); ++i) {
    const char c = s[i];
    if (c >= '0' && c <= '9') {
      digits = digits * 10 + static_cast<uint64_t>(c - '0');
      if (++count > 15) return false;
      if (decimals >= 0) ++decimals;
    } else if (c == '.' && decimals < 0) {
      decimals = 0;
    } else {
      return false;
    }
  }
  if (count == 0) return false;
  double v = static_cast<double>(digits);
  if (decimals > 0) v /= kPow10[decimals];
  out = negative ? -v : v;
  return true;
}

}  // namespace alog_number_detail

// True and `out` set when `s` is all one finite decimal number, optionally signed ("+2",
// "-3.5", "1e-320"): how every alog tool reads times, values and numeric arguments.
[[gnu::always_inline]] inline bool parseAlogNumber(std::string_view s, double& out) {
  if (s.empty()) return false;
  if (alog_number_detail::parsePlainDecimal(s, out)) return true;
  const char* first = s.data();
  // from_chars rejects a leading '+', which strtod-based readers accept ("+-5" is no number).
  if (*first == '+') {
    ++first;
    if (first != s.data() + s.size() && *first == '-') return false;
  }
  double value = 0;
  auto [ptr, ec] = std::from_chars(first, s.data() + s.size(), value);
  // "nan" and "inf" parse, but are no time or value a MOOS app posts.
  if (ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(value)) return false;
  out = value;
  return true;
}
