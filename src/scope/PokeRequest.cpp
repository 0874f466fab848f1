#include "PokeRequest.h"

#include <cstdlib>

#include "MBUtils.h"

namespace {
constexpr const char* kMoosTimeMacro = "@MOOSTIME";
}

std::optional<PokeRequest> PokeRequest::parse(const std::string& arg) {
  if (strBegins(arg, "-")) return std::nullopt;
  const size_t eq = arg.find('=');
  if (eq == std::string::npos) return std::nullopt;
  PokeRequest p;
  p.forced_string_ = eq > 0 && arg[eq - 1] == ':';
  p.var_ = stripBlankEnds(arg.substr(0, p.forced_string_ ? eq - 1 : eq));
  if (p.var_.empty() || strContainsWhite(p.var_)) return std::nullopt;
  p.raw_ = stripBlankEnds(arg.substr(eq + 1));
  if (!p.raw_.empty() && p.raw_.back() == ',')
    p.raw_ = stripBlankEnds(p.raw_.substr(0, p.raw_.size() - 1));
  return p;
}

PokeValue PokeRequest::valueAt(double moos_time) const {
  PokeValue v;
  if (isQuoted(raw_)) {
    v.sval = stripQuotes(raw_);
    return v;
  }
  // Whole-value macro: keep full precision instead of the two decimals of the text form.
  if (raw_ == kMoosTimeMacro && !forced_string_) {
    v.is_double = true;
    v.dval = moos_time;
    return v;
  }
  v.sval = findReplace(raw_, kMoosTimeMacro, doubleToString(moos_time, 2));
  if (!forced_string_ && isNumber(v.sval, false)) {
    v.is_double = true;
    v.dval = std::strtod(v.sval.c_str(), nullptr);
  }
  return v;
}
