#include "VehicleState.h"

#include <iterator>

#include "AngleUtils.h"
#include "MBUtils.h"

// Fields are `name=value` (x, y, heading, speed, depth) or bare numbers, which take the
// field of their position in that order: "0,0,180,0", and the mixed form the original's
// m2_berta writes, "x=180,y=0,heading=180, 0" (the 0 is the speed).
std::optional<VehicleState> parseVehiclePose(const std::string& spec, const VehicleState& base) {
  static const char* kByPosition[] = {"x", "y", "heading", "speed", "depth"};
  VehicleState s = base;
  bool any = false;
  size_t position = 0;
  for (const std::string& raw : parseString(spec, ',')) {
    std::string rest = stripBlankEnds(raw);
    if (rest.empty()) continue;
    const size_t at = position++;
    std::string param;
    if (rest.find('=') != std::string::npos)
      param = tolower(biteStringX(rest, '='));
    else if (at < std::size(kByPosition))
      param = kByPosition[at];
    double v = 0;
    if (param.empty() || !setDoubleOnString(v, rest)) return std::nullopt;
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
