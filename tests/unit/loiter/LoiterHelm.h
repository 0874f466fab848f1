// What the Loiter plugin tests share: a vehicle under a helm holding this build's plugins,
// and checks on the order in which it visits the polygon's vertices.
#pragma once

#include <boost/test/unit_test.hpp>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "AngleUtils.h"
#include "PluginHelm.h"
#include "XYFormatUtils.h"
#include "XYPolygon.h"

// A vehicle under a helm holding this build's plugins: it turns and speeds up instantly to
// what the helm decides.
struct LoiterHelm {
  PluginHelm helm;
  double x = 0, y = 0, heading = 0;
  HelmIterationResult last;
  std::map<std::string, std::string> latest;  // the helm posts only changes

  explicit LoiterHelm(const std::string& bhv) : helm(bhv, courseSpeedDomain(), "charlie") {}
  const std::vector<std::string>& problems() const { return helm.problems(); }
  void mail(const std::string& var, const std::string& v) { helm.mail(var, v); }
  // One helm iteration at the present pose, then one second of travel.
  HelmIterationResult& step() {
    helm.mail("NAV_HEADING", heading);
    last = helm.stepAt(x, y);
    for (const auto& p : last.posts) latest[p.var] = p.valueText();
    if (last.decided) {
      heading = last.decision["course"];
      const double speed = last.decision["speed"];
      helm.mail("NAV_SPEED", speed);
      x += speed * std::sin(degToRadians(heading));
      y += speed * std::cos(degToRadians(heading));
    }
    return last;
  }
  std::string post(const std::string& var) const { return lastPost(last, var); }
};

// Bearing from the polygon centre to the vertex the behavior reports heading for.
inline double vertexBearing(const XYPolygon& poly, const std::string& index) {
  const unsigned int i = std::stoul(index);
  return relAng(poly.get_centroid_x(), poly.get_centroid_y(), poly.get_vx(i), poly.get_vy(i));
}

// Flies `iterations` steps and returns the successive vertex bearings LOITER_INDEX names
// once stable, in the polygon as the behavior posts it (VIEW_POLYGON, traversal order).
inline std::vector<double> stableVertexBearings(LoiterHelm& h, int iterations) {
  std::vector<double> out;
  std::string prev;
  for (int i = 0; i < iterations; ++i) {
    h.step();
    const std::string index = h.latest["LOITER_INDEX"];
    if (index != prev && h.latest["LOITER_ACQUIRE"] == "0")
      out.push_back(vertexBearing(string_to_poly(h.latest["VIEW_POLYGON"]), index));
    prev = index;
  }
  return out;
}

// Each step is `step` degrees about the centroid, within the 3 degrees snapping to whole
// metres leaves between vertices.
inline void checkTurns(const std::vector<double>& bearings, double step) {
  BOOST_REQUIRE_GE(bearings.size(), 4u);
  for (size_t i = 1; i < bearings.size(); ++i)
    BOOST_CHECK_SMALL(angle180(bearings[i] - bearings[i - 1] - step), 3.0);
}
