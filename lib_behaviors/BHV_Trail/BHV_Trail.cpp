// Follows a contact at a relative position (users guide ch. 42): the trail point lies
// trail_range from the contact at trail_angle (relative to its heading, or absolute).
// Farther than `radius` from it, ownship heads for a point nm_radius ahead of the trail
// point, at full speed outside nm_radius and, inside, at a speed falling towards the
// contact's (Fig. 112); within `radius` it shadows the contact's heading and speed. Course
// and speed peaks (ZAIC_PEAK) are coupled into the function.
#include <algorithm>
#include <cmath>

#include "AngleUtils.h"
#include "BuildUtils.h"
#include "CourseSpeedCoupling.h"
#include "GeomUtils.h"
#include "IvPContactBehavior.h"
#include "MBUtils.h"
#include "XYPoint.h"
#include "ZAIC_PEAK.h"

namespace {

class BHV_Trail : public IvPContactBehavior {
 public:
  explicit BHV_Trail(IvPDomain domain) : IvPContactBehavior(subDomain(domain, "course,speed")) {}

  bool setParam(std::string param, std::string value) override {
    if (IvPContactBehavior::setParam(param, value)) return true;
    param = tolower(stripBlankEnds(param));
    value = stripBlankEnds(value);
    if (param == "trail_range") return setNonNegDoubleOnString(m_trail_range, value);
    if (param == "trail_angle") {
      double a = 0;
      if (!setDoubleOnString(a, value)) return false;
      m_trail_angle = angle360(a);
      return true;
    }
    if (param == "trail_angle_type") {
      const std::string t = tolower(value);
      if (t != "relative" && t != "absolute") return false;
      m_relative = t == "relative";
      return true;
    }
    if (param == "radius") return setPosDoubleOnString(m_radius, value);
    if (param == "nm_radius") return setPosDoubleOnString(m_nm_radius, value);
    if (param == "pwt_outer_dist" || param == "max_range")
      return setNonNegDoubleOnString(m_max_range, value);
    if (param == "no_alert_request") return setBooleanOnString(m_no_alert_request, value);
    if (param == "post_trail_dist_on_idle") return setBooleanOnString(m_post_on_idle, value);
    return false;
  }

  void onSetParamComplete() override {
    IvPContactBehavior::onSetParamComplete();
    if (m_nm_radius < m_radius) m_nm_radius = m_radius;
  }

  void onHelmStart() override {
    if (!m_no_alert_request) postAlertRequest(m_max_range, m_max_range);
  }

  void onIdleState() override {
    IvPContactBehavior::onIdleState();
    postMessage("PURSUIT", 0.0);
    if (m_post_on_idle && updatePlatformInfo()) postTrailDistance();
  }

  IvPFunction* onRunState() override {
    if (!updatePlatformInfo()) return nullptr;
    const XYPoint tp = trailPoint();
    const double dist = postTrailDistance();
    const bool relevant = m_max_range <= 0 || m_rel.range <= m_max_range;
    postMessage("PURSUIT", relevant ? 1.0 : 0.0);
    applyPriorityFraction(relevant ? 1 : 0);
    postBearingLine(relevant ? 1 : 0);
    postRunXFlags();
    if (!relevant) return nullptr;
    XYPoint marker(tp.x(), tp.y());
    marker.set_label(m_us_name + "_trail_point");
    marker.set_vertex_color("yellow");
    postMessage("VIEW_POINT", marker.get_spec(2));

    double course = m_cn.heading;
    double speed = m_cn.speed;
    if (dist > m_radius) {
      // Cut range to a point ahead of the trail point, so ownship arrives in step with it.
      double ax = 0, ay = 0;
      projectPoint(m_cn.heading, m_nm_radius, tp.x(), tp.y(), ax, ay);
      course = relAng(m_os.x, m_os.y, ax, ay);
      const double max_speed =
          m_domain.getVarHigh(static_cast<unsigned>(m_domain.getIndex("speed")));
      // Ahead of the trail point, ownship slows below the contact's speed to let it catch up.
      const double along = (m_os.x - tp.x()) * std::sin(degToRadians(m_cn.heading)) +
                           (m_os.y - tp.y()) * std::cos(degToRadians(m_cn.heading));
      if (along > 0)
        speed = m_cn.speed * std::max(0.0, 1 - along / m_nm_radius);
      else if (dist < m_nm_radius)
        speed =
            m_cn.speed + (max_speed - m_cn.speed) * (dist - m_radius) / (m_nm_radius - m_radius);
      else
        speed = max_speed;
    }
    postMessage("TRAIL_HEADING", std::round(course * 10) / 10);
    postMessage("TRAIL_SPEED", std::round(speed * 100) / 100);
    ZAIC_PEAK crs(subDomain(m_domain, "course"), "course");
    setTransitCoursePeak(crs, course);
    ZAIC_PEAK spd(subDomain(m_domain, "speed"), "speed");
    spd.setParams(speed, 0.1, 2.0, 50, 0, 100);
    std::string warnings;
    IvPFunction* ipf = coupleCourseSpeed(crs, spd, 50, warnings);
    if (!ipf) postWMessage("ZAIC problems: " + warnings);
    return ipf;
  }

 private:
  XYPoint trailPoint() const {
    const double angle = m_relative ? angle360(m_cn.heading + m_trail_angle) : m_trail_angle;
    double x = 0, y = 0;
    projectPoint(angle, m_trail_range, m_cn.x, m_cn.y, x, y);
    return XYPoint(x, y);
  }

  double postTrailDistance() {
    const XYPoint tp = trailPoint();
    const double dist = std::hypot(m_os.x - tp.x(), m_os.y - tp.y());
    postMessage("TRAIL_DISTANCE", std::round(dist * 100) / 100);
    return dist;
  }

  double m_trail_range = 50;
  double m_trail_angle = 180;
  bool m_relative = true;
  double m_radius = 5;
  double m_nm_radius = 20;
  double m_max_range = 0;
  bool m_no_alert_request = true;
  bool m_post_on_idle = true;
};

}  // namespace

extern "C" IvPBehavior* createBehavior(std::string name, IvPDomain domain) {
  return new BHV_Trail(domain);
}
