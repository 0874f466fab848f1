#include "VarDataPair.h"

#include <cstdlib>

#include "MBUtils.h"

VarDataPair VarDataPair::make(const std::string& var, const std::string& value,
                              const std::string& key) {
  VarDataPair p;
  p.var = var;
  p.sval = value;
  p.key = key;
  return p;
}

VarDataPair VarDataPair::make(const std::string& var, double value, const std::string& key) {
  VarDataPair p;
  p.var = var;
  p.is_string = false;
  p.dval = value;
  p.key = key;
  return p;
}

std::optional<VarDataPair> VarDataPair::parseFlag(const std::string& text) {
  std::string rest = text;
  const std::string var = biteStringX(rest, '=');
  if (var.empty() || strContainsWhite(var) || text.find('=') == std::string::npos)
    return std::nullopt;
  if (isQuoted(rest)) return make(var, stripQuotes(rest));
  if (isNumber(rest, false)) return make(var, std::strtod(rest.c_str(), nullptr));
  return make(var, rest);
}

std::string VarDataPair::valueText() const { return is_string ? sval : doubleToStringX(dval, 8); }
