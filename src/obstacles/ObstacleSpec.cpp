#include "ObstacleSpec.h"

#include "MBUtils.h"
#include "SpecPairs.h"
#include "XYFormatUtils.h"

std::string ObstacleSpec::spec(int precision) const {
  std::string s = poly.get_spec_pts(precision) + ",label=" + poly.get_label();
  if (duration >= 0) s += ",duration=" + doubleToStringX(duration, 2);
  return s;
}

std::optional<ObstacleSpec> parseObstacleSpec(const std::string& text) {
  ObstacleSpec out;
  std::string label;
  std::string rest;
  for (const SpecPair& p : splitSpecPairs(text)) {
    if (p.param == "duration") {
      if (!setDoubleOnString(out.duration, p.value)) return std::nullopt;
    } else if (p.param == "label" || p.param == "id") {
      label = p.value;
    } else {
      // The pair's value comes without the braces that kept its commas together.
      const std::string value = p.param == "pts" ? "{" + p.value + "}" : p.value;
      rest += (rest.empty() ? "" : ",") + (p.param.empty() ? value : p.param + "=" + value);
    }
  }
  out.poly = string_to_poly(rest);
  if (out.poly.size() < 3) return std::nullopt;
  out.poly.set_label(label);
  return out;
}
