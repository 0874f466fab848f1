#include <cmath>

#include "MBUtils.h"
#include "SpecPairs.h"
#include "XYFormatUtils.h"

XYPoint string_to_point(const std::string& spec) {
  const std::string s = stripBlankEnds(spec);
  // The simplified "60,-40" / "60, -40, 0" form.
  if (s.find('=') == std::string::npos) {
    std::vector<std::string> nums = parseString(s, ',');
    if (nums.size() < 2 || nums.size() > 3) return XYPoint();
    double v[3] = {0, 0, 0};
    for (size_t i = 0; i < nums.size(); ++i)
      if (!setDoubleOnString(v[i], nums[i]) || !std::isfinite(v[i])) return XYPoint();
    return XYPoint(v[0], v[1], v[2]);
  }
  XYPoint pt;
  bool x_set = false;
  bool y_set = false;
  double z = 0;
  double x = 0;
  double y = 0;
  for (const SpecPair& p : splitSpecPairs(s)) {
    if (p.param == "x") {
      if (!setDoubleOnString(x, p.value)) return XYPoint();
      x_set = true;
    } else if (p.param == "y") {
      if (!setDoubleOnString(y, p.value)) return XYPoint();
      y_set = true;
    } else if (p.param == "z") {
      if (!setDoubleOnString(z, p.value)) return XYPoint();
    } else if (!pt.set_param(p.param, p.value)) {
      return XYPoint();
    }
  }
  // 1e400 parses as a number but is no position.
  if (!x_set || !y_set || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
    return XYPoint();
  pt.set_vertex(x, y, z);
  return pt;
}
