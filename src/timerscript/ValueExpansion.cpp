#include "ValueExpansion.h"

#include "MBUtils.h"

namespace {

double termValue(const std::string& text) {
  double value = 0;
  const std::string term = stripBlankEnds(text);
  if (isNumber(term, false) && setDoubleOnString(value, term)) return value;
  return 0;
}

// "<a> <op> <b>" or a single term. The operator is the first + - * / after the first term,
// so a leading sign ("-2-5") and an exponent sign ("1e-3") belong to their number.
double evaluateGroup(const std::string& text) {
  const std::string expr = stripBlankEnds(text);
  for (size_t i = 1; i < expr.size(); ++i) {
    const char c = expr[i];
    if (c != '+' && c != '-' && c != '*' && c != '/') continue;
    const char before = expr[i - 1];
    if (before == 'e' || before == 'E') continue;
    if (std::string("+-*/").find(before) != std::string::npos) continue;
    const double a = termValue(expr.substr(0, i));
    const double b = termValue(expr.substr(i + 1));
    switch (c) {
      case '+': return a + b;
      case '-': return a - b;
      case '*': return a * b;
      default: return b == 0 ? 0 : a / b;
    }
  }
  return termValue(expr);
}

bool isArithmetic(const std::string& text) {
  return text.find_first_of("0123456789") != std::string::npos &&
         text.find_first_not_of("0123456789.eE+-*/ \t") == std::string::npos;
}

// Expands `text` from `pos`. Inside a group (depth > 0) it stops after the group's '}' and
// sets `closed`; at the top level a '}' is plain text.
std::string expandFrom(const std::string& text, size_t& pos, int depth, bool& closed,
                       const MacroLookup& lookup) {
  std::string out;
  while (pos < text.size()) {
    const char c = text[pos];
    if (c == '$' && pos + 1 < text.size() && (text[pos + 1] == '[' || text[pos + 1] == '{')) {
      // A macro is copied whole, so the '}' of ${X} does not close a group.
      const size_t close = text.find(text[pos + 1] == '[' ? ']' : '}', pos + 2);
      const size_t end = close == std::string::npos ? text.size() : close + 1;
      out.append(text, pos, end - pos);
      pos = end;
    } else if (c == '}' && depth > 0) {
      ++pos;
      closed = true;
      return out;
    } else if (c == '{') {
      const size_t open = ++pos;
      bool inner_closed = false;
      const std::string inner = expandFrom(text, pos, depth + 1, inner_closed, lookup);
      const bool has_macro = !macroNames(text.substr(open, pos - open)).empty();
      const std::string expanded = expandMacros(inner, lookup);
      if (inner_closed && (has_macro || isArithmetic(expanded)))
        out += doubleToStringX(evaluateGroup(expanded), 5);
      else
        out += "{" + inner + (inner_closed ? "}" : "");
    } else {
      out += c;
      ++pos;
    }
  }
  return out;
}

}  // namespace

std::string expandScriptValue(const std::string& text, const MacroLookup& lookup) {
  size_t pos = 0;
  bool closed = false;
  return expandMacros(expandFrom(text, pos, 0, closed, lookup), lookup);
}
