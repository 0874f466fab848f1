// pObstacleMgr's logic: given obstacles and point clusters, alerts for the helm, expiry.
#include <boost/test/unit_test.hpp>

#include "ObstacleManager.h"

namespace {
const char* kBox = "pts={100,0:110,0:110,-10:100,-10},label=ob_1";

std::vector<std::string> valuesOf(const Postings& posts, const std::string& var) {
  std::vector<std::string> out;
  for (const Posting& p : posts)
    if (p.var == var) out.push_back(p.is_double ? std::to_string(p.dval) : p.sval);
  return out;
}

ObstacleManager managerWithRequest(ObstacleManagerSettings s = {}) {
  ObstacleManager m(std::move(s));
  BOOST_REQUIRE(m.handleAlertRequest("name=avd_ob_,update_var=OBSTACLE_ALERT,alert_range=15"));
  return m;
}
}  // namespace

BOOST_AUTO_TEST_CASE(startup_announces_the_manager) {
  const Postings p = ObstacleManager::startupPostings();
  BOOST_REQUIRE(p.size() == 1u);
  BOOST_TEST(p[0].var == "OBM_CONNECT");
  BOOST_TEST(p[0].sval == "true");
}

BOOST_AUTO_TEST_CASE(given_obstacle_alerts_once_in_range_and_again_on_reentry) {
  ObstacleManager m = managerWithRequest();
  std::string why;
  BOOST_REQUIRE(m.handleGivenObstacle(std::string(kBox) + ",duration=50", 0, why));
  m.setOwnship(50, -5);  // 50 m away: no alert
  BOOST_TEST(valuesOf(m.iterate(1), "OBSTACLE_ALERT").empty());
  m.setOwnship(90, -5);  // 10 m
  const Postings in = m.iterate(2);
  BOOST_TEST(valuesOf(in, "OBSTACLE_ALERT") ==
                 std::vector<std::string>{"name=avd_ob_ob_1#poly=pts={100,0:110,0:110,-10:100,"
                                          "-10},label=ob_1#id=ob_1"},
             boost::test_tools::per_element());
  BOOST_TEST(valuesOf(in, "OBM_DIST_TO_OBJ") == std::vector<std::string>{"OB_1,10.0"},
             boost::test_tools::per_element());
  // Nothing new, no new alert.
  m.setOwnship(91, -5);
  BOOST_TEST(valuesOf(m.iterate(3), "OBSTACLE_ALERT").empty());
  // Out of range and back: announced as if new.
  m.setOwnship(60, -5);
  const Postings out = m.iterate(4);
  BOOST_TEST(valuesOf(out, "OBSTACLE_ALERT").empty());
  BOOST_TEST(valuesOf(out, "OBM_DIST_TO_OBJ").empty());  // close only, by default
  m.setOwnship(95, -5);
  BOOST_TEST(valuesOf(m.iterate(5), "OBSTACLE_ALERT").size() == 1u);
  // A refresh from the simulator is an update: announced again while in range.
  BOOST_REQUIRE(m.handleGivenObstacle(std::string(kBox) + ",duration=50", 5, why));
  BOOST_TEST(valuesOf(m.iterate(6), "OBSTACLE_ALERT").size() == 1u);
}

BOOST_AUTO_TEST_CASE(mail_obstacles_need_a_duration_and_expire_without_refresh) {
  ObstacleManager m = managerWithRequest();
  std::string why;
  BOOST_TEST(!m.handleGivenObstacle(kBox, 0, why));
  BOOST_TEST(why == "no duration (given_max_duration is on)");
  BOOST_TEST(!m.handleGivenObstacle(std::string(kBox) + ",duration=61", 0, why));
  BOOST_TEST(m.handleGivenObstacle(std::string(kBox) + ",duration=5", 0, why));
  m.setOwnship(0, 0);
  BOOST_TEST(valuesOf(m.iterate(4), "OBM_RESOLVED").empty());
  BOOST_TEST(valuesOf(m.iterate(5.5), "OBM_RESOLVED") == std::vector<std::string>{"ob_1"},
             boost::test_tools::per_element());
  BOOST_TEST(m.obstacles().empty());

  ObstacleManagerSettings off;
  off.given_max_duration = -1;
  ObstacleManager n(off);
  BOOST_TEST(n.handleGivenObstacle(kBox, 0, why));
  n.setOwnship(0, 0);
  BOOST_TEST(valuesOf(n.iterate(1000), "OBM_RESOLVED").empty());
}

BOOST_AUTO_TEST_CASE(configured_obstacles_stay_and_general_alerts_go_out_at_any_range) {
  ObstacleManagerSettings s;
  s.given_obstacles.push_back(*parseObstacleSpec(kBox));
  s.general_alerts.push_back(
      *parseObstacleAlert("update_var=GEN_ALERT, alert_range=40000", "gen_alert_", 20));
  ObstacleManager m(s);
  m.setOwnship(-1000, 0);
  const Postings p = m.iterate(1);
  BOOST_TEST(valuesOf(p, "GEN_ALERT") ==
                 std::vector<std::string>{"name=gen_alert_ob_1#poly=pts={100,0:110,0:110,-10:"
                                          "100,-10},label=ob_1#id=ob_1"},
             boost::test_tools::per_element());
  BOOST_TEST(valuesOf(m.iterate(1e6), "OBM_RESOLVED").empty());
  BOOST_TEST(m.obstacles().size() == 1u);
}

BOOST_AUTO_TEST_CASE(least_distance_ever_is_posted_when_it_shrinks) {
  ObstacleManagerSettings s;
  s.given_obstacles.push_back(*parseObstacleSpec(kBox));
  ObstacleManager m(s);
  m.setOwnship(50, -5);
  BOOST_TEST(valuesOf(m.iterate(1), "OBM_MIN_DIST_EVER").size() == 1u);
  BOOST_TEST(m.minDistEver() == 50);
  m.setOwnship(40, -5);
  BOOST_TEST(valuesOf(m.iterate(2), "OBM_MIN_DIST_EVER").empty());
  m.setOwnship(70, -5);
  BOOST_TEST(valuesOf(m.iterate(3), "OBM_MIN_DIST_EVER").size() == 1u);
  BOOST_TEST(m.minDistEver() == 30);
}

BOOST_AUTO_TEST_CASE(tracked_points_cluster_into_a_hull_that_follows_them_and_ages_out) {
  ObstacleManagerSettings s;
  s.max_age_per_point = 10;
  ObstacleManager m = managerWithRequest(s);
  m.setOwnship(0, 0);
  for (const char* pt : {"x=10,y=0,label=47", "x=12,y=0,label=47", "x=11,y=2,label=47"})
    m.handleTrackedFeature(pt, 0);
  m.handleTrackedFeature("x=11,label=47", 0);  // no y
  BOOST_TEST(m.pointsReceived() == 4u);
  BOOST_TEST(m.pointsInvalid() == 1u);
  const Postings first = m.iterate(1);
  const auto alerts = valuesOf(first, "OBSTACLE_ALERT");
  BOOST_REQUIRE(alerts.size() == 1u);
  BOOST_TEST(alerts[0].find("name=avd_ob_47#poly=pts={") == 0u);
  BOOST_TEST(m.obstacles().at("47").poly.size() == 3u);
  // A new point moves the hull: an update for the spawned behavior.
  m.handleTrackedFeature("x=13,y=3,key=47", 2);
  BOOST_TEST(valuesOf(m.iterate(3), "OBSTACLE_ALERT").size() == 1u);
  BOOST_TEST(m.obstacles().at("47").poly.size() == 4u);
  // All points age out: the obstacle is resolved.
  BOOST_TEST(valuesOf(m.iterate(13), "OBM_RESOLVED") == std::vector<std::string>{"47"},
             boost::test_tools::per_element());
  BOOST_TEST(m.clustersReleased() == 1u);
}

BOOST_AUTO_TEST_CASE(points_beyond_the_ignore_range_are_ignored) {
  ObstacleManagerSettings s;
  s.ignore_range = 40;
  ObstacleManager m(s);
  m.setOwnship(0, 0);
  m.handleTrackedFeature("x=50,y=0,label=a", 0);
  m.handleTrackedFeature("x=30,y=0,label=a", 0);
  BOOST_TEST(m.pointsIgnored() == 1u);
  BOOST_TEST(m.obstacles().at("a").cluster.size() == 1u);
}

BOOST_AUTO_TEST_CASE(alert_requests_replace_each_other_and_bad_ones_are_refused) {
  ObstacleManager m = managerWithRequest();
  BOOST_TEST(m.alertRange() == 15);
  BOOST_TEST(m.handleAlertRequest("alert_range=30, update_var=OTHER"));
  BOOST_TEST(m.requestedAlert()->update_var == "OTHER");
  BOOST_TEST(m.alertRange() == 30);
  BOOST_TEST(!m.handleAlertRequest("alert_range=30"));
  BOOST_TEST(!m.handleAlertRequest("update_var=X, alert_range=near"));
}

BOOST_AUTO_TEST_CASE(view_polygons_when_asked_for) {
  ObstacleManagerSettings s;
  s.post_view_polys = true;
  s.obstacles_color = "orange";
  s.given_obstacles.push_back(*parseObstacleSpec(kBox));
  ObstacleManager m(s);
  m.setOwnship(0, 0);
  const auto views = valuesOf(m.iterate(1), "VIEW_POLYGON");
  BOOST_REQUIRE(views.size() == 1u);
  BOOST_TEST(views[0].find("pts={100,0:110,0:110,-10:100,-10},label=ob_1,") == 0u);
  BOOST_TEST(views[0].find("edge_color=orange") != std::string::npos);
  BOOST_TEST(valuesOf(m.iterate(2), "VIEW_POLYGON").empty());
}
