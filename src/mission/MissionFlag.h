// A flag: a variable and the value to post to it, configured as "VAR = value" (pAutoPoke's
// `flag`, pMissionEval's pass/fail/result flags). The value may hold $[MACRO]s, so its type
// is decided when it is posted, after expansion.
#pragma once

#include <optional>
#include <string>

struct MissionFlag {
  std::string var;
  std::string value;    // as configured, quotes removed
  bool quoted = false;  // double quotes force a string even if the text is numeric

  // nullopt without an '=' or without a variable name (or one holding white space).
  static std::optional<MissionFlag> parse(const std::string& text);

  // A numeric value posts as a double, anything else as a string (guide ch. 48 typing):
  // the number to post, or nullopt to post the text.
  std::optional<double> numberValue(const std::string& expanded_value) const;
  std::string text() const { return var + "=" + value; }
};
