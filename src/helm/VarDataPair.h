// A variable-value pair the helm posts: a flag from the .bhv file or a behavior's message.
#pragma once

#include <optional>
#include <string>

struct VarDataPair {
  std::string var;
  bool is_string = true;
  std::string sval;
  double dval = 0;
  // Duplication-filter key given by the poster ("repeatable" = never filtered).
  std::string key;
  // The source-aux the helm posts it with, as the original's: "<iteration>:<behavior>" for
  // a behavior's posts, "<behavior>" for BHV_IPF, HELM_MODE, HELM_VAR_INIT,
  // HELM_STARTUP_MSG; empty for the helm's own.
  std::string aux;

  static VarDataPair make(const std::string& var, const std::string& value,
                          const std::string& key = "");
  static VarDataPair make(const std::string& var, double value, const std::string& key = "");

  // Parses a flag "VAR = value": a numeric value becomes a double, a quoted value stays a
  // string with its quotes removed. nullopt when there is no '=' or no variable name.
  static std::optional<VarDataPair> parseFlag(const std::string& text);

  // The value as text (doubles without trailing zeros), e.g. for the duplication filter.
  std::string valueText() const;
};
