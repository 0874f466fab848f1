#include "ObstacleMgr.h"

#include <iomanip>

#include "MBUtils.h"
#include "MOOSTime.h"
#include "PostingSink.h"
#include "ReportTable.h"

namespace {
ParamTable::Handler count(unsigned int& target) {
  return [&target](const std::string& v, std::string& why) {
    if (!setUIntOnString(target, v) || target == 0) return why = "expected an integer > 0", false;
    return true;
  };
}

}  // namespace

ObstacleMgr::ObstacleMgr() {
  SetAppSynopsis(
      "pObstacleMgr keeps the vehicle's obstacles, from sensed points clustered by label "
      "(TRACKED_FEATURE: convex hull or lasso), GIVEN_OBSTACLE mail and given_obstacle lines, "
      "and alerts the helm (OBM_ALERT_REQUEST) about each obstacle within the alert range, "
      "so it spawns one AvoidObstacle behavior per obstacle.");
  ObstacleManagerSettings& s = m_settings;
  ParamTable& t = Params();
  t.add("point_var", s.point_var, "the variable of sensed points");
  t.add("max_pts_per_cluster", "int > 0", "20", "points kept per cluster (oldest go first)",
        count(s.max_pts_per_cluster));
  t.add("max_age_per_point", s.max_age_per_point, "seconds a point is kept");
  t.add("alert_range", s.alert_range, "range (m) of alerts, until an alert request sets it");
  t.add("ignore_range", s.ignore_range, "points farther (m) from ownship are ignored (-1: off)");
  t.add("lasso", s.shape.lasso, "a regular polygon around each cluster's mean, not its hull");
  t.add("lasso_points", "int > 0", "6", "vertices of the lasso polygon",
        count(s.shape.lasso_points));
  t.add("lasso_radius", s.shape.lasso_radius, "radius (m, to a vertex) of the lasso polygon");
  t.add(
      "given_obstacle", "pts={..},label=..", "", "an obstacle known beforehand (repeatable)",
      [&s](const std::string& v, std::string& why) {
        auto spec = parseObstacleSpec(v);
        if (!spec || spec->label().empty())
          return why = "expected a convex polygon with a label", false;
        s.given_obstacles.push_back(*spec);
        return true;
      },
      true);
  t.add("given_max_duration", "seconds or off", "60",
        "the longest duration GIVEN_OBSTACLE may carry (off: none needed)",
        [&s](const std::string& v, std::string& why) {
          if (tolower(stripBlankEnds(v)) == "off") return s.given_max_duration = -1, true;
          if (!setNonNegDoubleOnString(s.given_max_duration, v))
            return why = "expected seconds or off", false;
          return true;
        });
  t.add(
      "general_alert", "update_var=..,alert_range=..[,name=..]", "",
      "a standing alert besides the requested one (repeatable; name default gen_alert_)",
      [&s](const std::string& v, std::string& why) {
        auto a = parseObstacleAlert(v, "gen_alert_", s.alert_range);
        if (!a) return why = "expected update_var=<var>, alert_range=<m>", false;
        s.general_alerts.push_back(*a);
        return true;
      },
      true);
  t.add("post_dist_to_polys", "true|false|close", "close",
        "OBM_DIST_TO_OBJ for every obstacle, none, or those within the alert range",
        [&s](const std::string& v, std::string& why) {
          const std::string m = tolower(stripBlankEnds(v));
          if (m == "true") return s.post_dist_to_polys = DistPosting::All, true;
          if (m == "false") return s.post_dist_to_polys = DistPosting::Off, true;
          if (m == "close") return s.post_dist_to_polys = DistPosting::Close, true;
          return why = "expected true, false or close", false;
        });
  t.add("post_view_polys", s.post_view_polys, "draw each obstacle (VIEW_POLYGON)");
  t.add("obstacles_color", s.obstacles_color, "color of the drawn obstacles");
  t.add("poly_label_thresh", "int", "25", "more obstacles than this: labels not drawn",
        count(s.poly_label_thresh));
  t.add("poly_shade_thresh", "int", "100", "more obstacles than this: no fill",
        count(s.poly_shade_thresh));
  t.add("poly_vertex_thresh", "int", "150", "more obstacles than this: no vertices",
        count(s.poly_vertex_thresh));
  t.add("app_logging", "true|false|file", "false", "accepted; this app keeps no log of its own",
        [](const std::string&, std::string&) { return true; });
  Interface()
      .subscribes("NAV_X, NAV_Y", "ownship's position")
      .subscribes("GIVEN_OBSTACLE", "pts={..},label=..,duration=.. (an obstacle, refreshed)")
      .subscribes("OBM_ALERT_REQUEST", "name=..,update_var=..,alert_range=.. (from the helm)")
      .subscribes("TRACKED_FEATURE", "x=..,y=..,label=.. (a sensed point; point_var)")
      .publishes("<update_var>", "name=<name><id>#poly=pts={..},label=<id>#id=<id>")
      .publishes("OBM_CONNECT", "true, at start-up (the obstacle simulator re-posts)")
      .publishes("OBM_RESOLVED", "the id of an obstacle forgotten")
      .publishes("OBM_DIST_TO_OBJ", "<ID>,<dist> per obstacle (post_dist_to_polys)")
      .publishes("OBM_MIN_DIST_EVER", "the least distance to any obstacle so far")
      .publishes("VIEW_POLYGON", "each obstacle, with post_view_polys");
}

bool ObstacleMgr::OnStartUp() {
  AppCastingMOOSApp::OnStartUp();
  m_manager = std::make_unique<ObstacleManager>(m_settings);
  registerVariables();
  return true;
}

bool ObstacleMgr::OnConnectToServer() {
  AppCastingMOOSApp::OnConnectToServer();
  registerVariables();
  return true;
}

void ObstacleMgr::registerVariables() {
  for (const std::string& v :
       {std::string("NAV_X"), std::string("NAV_Y"), std::string("GIVEN_OBSTACLE"),
        std::string("OBM_ALERT_REQUEST"), m_settings.point_var})
    Register(v, 0);
}

bool ObstacleMgr::OnNewMail(MOOSMSG_LIST& mail) {
  AppCastingMOOSApp::OnNewMail(mail);
  const double now = MOOSTime();
  for (const CMOOSMsg& msg : mail) {
    const std::string& key = msg.GetKey();
    if (key == "NAV_X" && msg.IsDouble())
      m_manager->setOwnship(msg.GetDouble(), std::nullopt);
    else if (key == "NAV_Y" && msg.IsDouble())
      m_manager->setOwnship(std::nullopt, msg.GetDouble());
    else if (key == "GIVEN_OBSTACLE") {
      std::string why;
      if (!m_manager->handleGivenObstacle(msg.GetString(), now, why))
        reportRunWarning("Bad GIVEN_OBSTACLE (" + why + "): " + msg.GetString());
    } else if (key == "OBM_ALERT_REQUEST") {
      if (m_manager->handleAlertRequest(msg.GetString()))
        reportEvent("Alert request: " + msg.GetString());
      else
        reportRunWarning("Bad OBM_ALERT_REQUEST: " + msg.GetString());
    } else if (key == m_settings.point_var) {
      m_manager->handleTrackedFeature(msg.GetString(), now);
    }
  }
  return true;
}

bool ObstacleMgr::Iterate() {
  AppCastingMOOSApp::Iterate();
  if (!m_connect_posted) {
    notifyPostings(*this, ObstacleManager::startupPostings());
    m_connect_posted = true;
  }
  notifyPostings(*this, m_manager->iterate(MOOSTime()));
  AppCastingMOOSApp::PostReport();
  return true;
}

bool ObstacleMgr::buildReport() {
  const ObstacleManager& m = *m_manager;
  const ObstacleManagerSettings& s = m.settings();
  const auto& alert = m.requestedAlert();
  m_msgs << "Configuration (point handling):\n";
  m_msgs << "  point_var:           " << s.point_var << "\n";
  m_msgs << "  max_pts_per_cluster: " << s.max_pts_per_cluster << "\n";
  m_msgs << "  max_age_per_point:   " << doubleToStringX(s.max_age_per_point, 2) << "\n";
  m_msgs << "  ignore_range:        " << doubleToStringX(s.ignore_range, 2) << "\n";
  m_msgs << "Configuration (alerts):\n";
  m_msgs << "  alert_var:           " << (alert ? alert->update_var : "n/a") << "\n";
  m_msgs << "  alert_name:          " << (alert ? alert->name : "n/a") << "\n";
  m_msgs << "  alert_range:         " << doubleToStringX(m.alertRange(), 2) << "\n";
  for (const ObstacleAlert& g : s.general_alerts)
    m_msgs << "  general_alert:       " << g.update_var << " (" << g.name << ", "
           << doubleToStringX(g.alert_range, 2) << ")\n";
  m_msgs << "Configuration (lasso option):\n";
  m_msgs << "  lasso:               " << boolToString(s.shape.lasso) << "\n";
  m_msgs << "  lasso_points:        " << s.shape.lasso_points << "\n";
  m_msgs << "  lasso_radius:        " << doubleToStringX(s.shape.lasso_radius, 2) << "\n";
  m_msgs << std::string(60, '=') << "\n";
  m_msgs << "State:\n";
  const auto x = m.navX(), y = m.navY();
  m_msgs << "  Nav Position:      ";
  if (x && y)
    m_msgs << "(" << doubleToStringX(*x, 1) << "," << doubleToStringX(*y, 1) << ")\n";
  else
    m_msgs << "unknown\n";
  unsigned int polys = 0;
  for (const auto& [label, r] : m.obstacles())
    if (r.poly.size() >= 3) ++polys;
  m_msgs << "  Points Received:   " << m.pointsReceived() << "\n";
  m_msgs << "  Points Invalid:    " << m.pointsInvalid() << "\n";
  m_msgs << "  Points Ignored:    " << m.pointsIgnored() << "\n";
  m_msgs << "  Polygon obstacles: " << polys << "\n";
  m_msgs << "  Clusters:          " << m.clusterCount() << "\n";
  m_msgs << "  Clusters released: " << m.clustersReleased() << "\n";
  m_msgs << "  Min Dist Ever:     " << doubleToStringX(m.minDistEver(), 2) << "\n\n";
  ReportTable table({{"ObstacleKey", "Points", "HullSize", "Updates", "Range"}});
  for (const auto& [label, r] : m.obstacles()) {
    const bool points = r.source == ObstacleManager::Record::Source::Points;
    table.addRow({label, points ? uintToString(r.cluster.size()) : "n/a",
                  uintToString(r.poly.size()), uintToString(r.version),
                  r.dist < 0 ? "-" : doubleToString(r.dist, 1)});
  }
  m_msgs << table.text();
  return true;
}
