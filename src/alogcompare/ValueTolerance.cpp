#include "ValueTolerance.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

#include "MBUtils.h"

namespace {

bool isDigit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// Whether a number starts at `i`, and where it ends: digits with at most one point,
// after an optional sign that does not continue a word ("-44" in "x=-44", not the "-" of
// "waypt-2"). Digits within a word count too: "RCVD_3" holds the number 3.
bool numberAt(std::string_view s, size_t i, size_t& end) {
  const bool in_word = i > 0 && (std::isalnum(static_cast<unsigned char>(s[i - 1])) ||
                                 s[i - 1] == '_' || s[i - 1] == '.');
  size_t j = i;
  if (s[j] == '-' || s[j] == '+') {
    if (in_word) return false;
    ++j;
  } else if (s[j] == '.' && in_word) {
    return false;
  }
  size_t digits = 0;
  bool point = false;
  for (; j < s.size(); ++j) {
    if (isDigit(s[j])) {
      ++digits;
    } else if (s[j] == '.' && !point) {
      point = true;
    } else {
      break;
    }
  }
  if (digits == 0) return false;
  end = j;
  return true;
}

struct Token {
  bool number = false;
  std::string_view text;
  double value = 0;
};

// The next text run or number of `s` from `pos`.
Token nextToken(std::string_view s, size_t& pos) {
  Token t;
  size_t end = 0;
  if (numberAt(s, pos, end)) {
    t.number = true;
    t.text = s.substr(pos, end - pos);
    t.value = std::strtod(std::string(t.text).c_str(), nullptr);
    pos = end;
    return t;
  }
  const size_t start = pos;
  ++pos;
  while (pos < s.size() && !numberAt(s, pos, end)) ++pos;
  t.text = s.substr(start, pos - start);
  return t;
}

}  // namespace

bool ValueTolerance::numbersMatch(double a, double b) const {
  const double d = std::fabs(a - b);
  return d <= abs || d <= pct / 100 * std::max(std::fabs(a), std::fabs(b));
}

bool ValueTolerance::valuesMatch(std::string_view a, std::string_view b) const {
  if (a == b) return true;
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    const Token ta = nextToken(a, i);
    const Token tb = nextToken(b, j);
    if (ta.number != tb.number) return false;
    if (ta.number ? !numbersMatch(ta.value, tb.value) : ta.text != tb.text) return false;
  }
  return i == a.size() && j == b.size();
}

bool ValueTolerance::parse(const std::string& text) {
  std::string t = stripBlankEnds(text);
  const bool relative = !t.empty() && t.back() == '%';
  if (relative) t.pop_back();
  double v = 0;
  if (!isNumber(t) || (v = std::atof(t.c_str())) < 0) return false;
  (relative ? pct : abs) = v;
  return true;
}

std::string ValueTolerance::describe() const {
  if (pct > 0 && abs > 0) return doubleToStringX(abs) + " or " + doubleToStringX(pct) + "%";
  return pct > 0 ? doubleToStringX(pct) + "%" : doubleToStringX(abs);
}
