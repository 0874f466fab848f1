#include "NumberFormat.h"

#include "MBUtils.h"

std::string withCommas(uint64_t value) {
  std::string digits = std::to_string(value);
  std::string out;
  out.reserve(digits.size() + digits.size() / 3);
  for (size_t i = 0; i < digits.size(); ++i) {
    if (i != 0 && (digits.size() - i) % 3 == 0) out.push_back(',');
    out.push_back(digits[i]);
  }
  return out;
}

std::string percentOf(double part, double whole) {
  return doubleToString(whole > 0 ? 100.0 * part / whole : 0.0, 2);
}
