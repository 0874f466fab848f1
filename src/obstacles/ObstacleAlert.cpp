#include "ObstacleAlert.h"

#include "MBUtils.h"

std::string ObstacleAlert::alertFor(const XYPolygon& poly, int precision) const {
  const std::string& label = poly.get_label();
  return "name=" + name + label + "#poly=" + poly.get_spec_pts(precision) + ",label=" + label +
         "#id=" + label;
}

std::optional<ObstacleAlert> parseObstacleAlert(const std::string& text,
                                                const std::string& default_name,
                                                double default_range) {
  ObstacleAlert a;
  a.name = default_name;
  a.alert_range = default_range;
  for (const std::string& part : parseString(text, ',')) {
    std::string value = part;
    const std::string param = tolower(biteStringX(value, '='));
    if (param == "name")
      a.name = value;
    else if (param == "update_var")
      a.update_var = value;
    else if (param == "alert_range") {
      if (!setNonNegDoubleOnString(a.alert_range, value)) return std::nullopt;
    } else if (!param.empty())
      return std::nullopt;
  }
  if (a.update_var.empty() || strContainsWhite(a.update_var)) return std::nullopt;
  return a;
}
