// One variable-value pair given to uPokeDB (users guide 56.2-56.3): `VAR=value` posts a
// double when the value is numeric and a string otherwise; `VAR:=value` always posts a
// string; a double-quoted value is a string. `@MOOSTIME` in the value is replaced by the
// MOOS time at the moment of the poke. A trailing comma (`DEPLOY=true, RETURN=false`, as the
// guide writes it) separates pairs and is not part of the value.
#pragma once

#include <optional>
#include <string>

struct PokeValue {
  bool is_double = false;
  double dval = 0;
  std::string sval;
};

class PokeRequest {
 public:
  // Nothing if `arg` is not a pair (no '=', empty name, or an option such as --host=).
  static std::optional<PokeRequest> parse(const std::string& arg);

  const std::string& var() const { return var_; }
  const std::string& rawValue() const { return raw_; }
  bool forcedString() const { return forced_string_; }

  // The value to post at MOOS time `moos_time`, macros expanded and type decided.
  PokeValue valueAt(double moos_time) const;

 private:
  std::string var_;
  std::string raw_;
  bool forced_string_ = false;
};
