// Colors as MOOS-IvP apps accept them (users guide ch. 21): a name from the Colors appendix
// (case-insensitive, '_' allowed as a separator: "dark_blue"), "hex:00,00,8b", or three
// fractions "0,0,0.545" (',' '%' '$' or '#' as the one delimiter). "invisible", "empty" and
// "off" mean "do not draw".
#pragma once

#include <optional>
#include <string>

struct SceneColor {
  double r = 0, g = 0, b = 0;  // each in [0,1]
  bool invisible = false;

  // "#rrggbb" (the browser's form); "" for an invisible color.
  std::string hex() const;
  bool operator==(const SceneColor&) const = default;
};

// Nothing for a string that is no color.
std::optional<SceneColor> parseColor(const std::string& spec);
// As parseColor, with `fallback` for an unset ("") or bad spec.
SceneColor colorOr(const std::string& spec, const SceneColor& fallback);
bool isColor(const std::string& spec);
