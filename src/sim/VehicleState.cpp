#include "VehicleState.h"

#include "AngleUtils.h"
#include "MBUtils.h"

std::optional<VehicleState> parseVehiclePose(const std::string& spec, const VehicleState& base) {
  VehicleState s = base;
  bool any = false;
  for (const std::string& raw : parseString(spec, ',')) {
    std::string rest = stripBlankEnds(raw);
    if (rest.empty()) continue;
    const std::string param = tolower(biteStringX(rest, '='));
    double v = 0;
    if (!setDoubleOnString(v, rest)) return std::nullopt;
    if (param == "x")
      s.x = v;
    else if (param == "y")
      s.y = v;
    else if (param == "heading")
      s.heading = angle360(v);
    else if (param == "speed")
      s.speed = v;
    else if (param == "depth")
      s.depth = (v < 0) ? 0 : v;
    else
      return std::nullopt;
    any = true;
  }
  if (!any) return std::nullopt;
  return s;
}
