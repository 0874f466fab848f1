// The AvoidObstacle behavior in a helm with this build's plugins: the template's alert
// request, spawning from an alert, steering a simple vehicle around the obstacle a waypoint
// leads it into, completion, OBM_RESOLVED, and the other names it goes by.
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "AvoidObstacleBehavior.h"
#include "GeomUtils.h"
#include "MarinePIDController.h"
#include "MarineSimModel.h"
#include "PluginHelm.h"
#include "XYFormatUtils.h"

namespace {
const char* kOb3 = "pts={59,-101:64,-105:64,-112:59,-116:53,-116:48,-112:48,-105:53,-101}";

// The Bo-Alpha mission's template (meta_vehicle.bhv) and a waypoint through ob_3.
std::string boAlphaBhv(const std::string& type = "BHV_AvoidObstacleV24") {
  return "Behavior = " + type +
         "\n{\n name = avd_ob_\n pwt = 500\n templating = spawn\n updates = OBSTACLE_ALERT\n"
         " use_refinery = true\n allowable_ttc = 5\n min_util_cpa_dist = 3\n"
         " max_util_cpa_dist = 7\n pwt_outer_dist = 15\n pwt_inner_dist = 5\n"
         " completed_dist = 15\n}\n"
         "Behavior = BHV_Waypoint\n{\n name = wpt\n pwt = 100\n speed = 1.4\n"
         " points = 120,-108.5\n lead = 8\n}\n";
}

struct Helm : PluginHelm {
  explicit Helm(const std::string& bhv) : PluginHelm(bhv, courseSpeedDomain(21)) {
    for (const auto& p : problems()) BOOST_ERROR(p);
  }
};

std::string alertFor(const std::string& id) {
  return "name=avd_ob_" + id + "#poly=" + kOb3 + ",label=" + id + "#id=" + id;
}

bool lifeEvent(const HelmIterationResult& r, const std::string& what) {
  for (const std::string& v : postsOf(r, "IVPHELM_LIFE_EVENT"))
    if (v.find(what) != std::string::npos) return true;
  return false;
}
}  // namespace

BOOST_AUTO_TEST_CASE(priority_grows_from_the_outer_to_the_inner_distance) {
  using G = AvoidObstacleBehavior::Grade;
  BOOST_TEST(AvoidObstacleBehavior::priorityFraction(20, 5, 15, G::Linear) == 0);
  BOOST_TEST(AvoidObstacleBehavior::priorityFraction(15, 5, 15, G::Linear) == 0);
  BOOST_TEST(AvoidObstacleBehavior::priorityFraction(10, 5, 15, G::Linear) == 0.5);
  BOOST_TEST(AvoidObstacleBehavior::priorityFraction(10, 5, 15, G::Quadratic) == 0.25);
  BOOST_TEST(AvoidObstacleBehavior::priorityFraction(4, 5, 15, G::Linear) == 1);
}

BOOST_AUTO_TEST_CASE(template_asks_for_alerts_at_helm_start) {
  Helm h(boAlphaBhv());
  h.mail("NAV_X", 0.0);
  h.mail("NAV_Y", -108.5);
  const auto r = h.step();
  BOOST_TEST(postsOf(r, "OBM_ALERT_REQUEST") ==
                 std::vector<std::string>{"name=avd_ob_,update_var=OBSTACLE_ALERT,alert_range=15"},
             boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(a_spawned_instance_steers_a_vehicle_around_the_obstacle) {
  Helm h(boAlphaBhv());
  const XYPolygon ob3 = string_to_poly(kOb3);
  double x = 0, y = -108.5;
  h.stepAt(x, y, 0.25);
  bool spawned = false, settings = false, drawn = false, died = false;
  double least = 1e9;
  for (int i = 0; i < 1200 && x < 110; ++i) {
    // pObstacleMgr's part: alert once within 15 m.
    if (!spawned && ob3.dist_to_poly(x, y) < 15) {
      h.mail("OBSTACLE_ALERT", alertFor("ob_3"));
      spawned = true;
    }
    const auto r = h.stepAt(x, y, 0.25);
    for (const std::string& s : postsOf(r, "BHV_SETTINGS"))
      settings = settings || s == "type=BHV_AvoidObstacleV24,name=avd_ob_ob_3,allowable_ttc=5.00,"
                                  "min_util_cpa=3.00,max_util_cpa=7.00,pwt_outer_dist=15.00,"
                                  "pwt_inner_dist=5.00,completed_dist=15.00";
    for (const std::string& v : postsOf(r, "VIEW_POLYGON"))
      drawn = drawn || v.rfind(std::string(kOb3) + ",label=ob_3,label_color=white,", 0) == 0;
    died = died || lifeEvent(r, "bname=avd_ob_ob_3, btype=BHV_AvoidObstacleV24, event=death");
    BOOST_REQUIRE(r.decided);
    // A vehicle that turns and runs at once.
    h.mail("NAV_SPEED", r.decision.at("speed"));
    projectPoint(r.decision.at("course"), r.decision.at("speed") * 0.25, x, y, x, y);
    least = std::min(least, ob3.dist_to_poly(x, y));
  }
  BOOST_TEST(spawned);
  BOOST_TEST(settings);
  BOOST_TEST(drawn);
  BOOST_TEST(x >= 110);                                    // got past
  BOOST_TEST(least >= 1.5, "closest approach " << least);  // 2.1 m here
  BOOST_TEST(died);                                        // beyond completed_dist on the far side
}

// Bo-Alpha's collision, closed loop as the mission runs it (helm 4 Hz, pMarinePID and
// uSimMarine at 10 Hz, the mission's gains): ben on its way home to (150,-130), slowed to
// 0.2 m/s by its AvoidCollision with abe, 9 m off ob_2 and heading at it. Rated over 0.2 m/s
// x 5 s = 1 m of path, the course straight at the obstacle looked clear: the vehicle crept
// to 0.6 m, where no turn on its radius cleared the buffers any more, the function came out
// flat and the waypoint took it through (docs/avoid-obstacle.md).
BOOST_AUTO_TEST_CASE(a_slow_vehicle_heading_home_past_ob_2_does_not_hit_it) {
  const char* ob2 = "pts={82,-65:87,-70:87,-76:82,-81:76,-81:71,-76:71,-70:76,-65}";
  Helm h(
      "Behavior = BHV_AvoidObstacleV24\n{\n name = avd_ob_\n pwt = 500\n"
      " templating = spawn\n updates = OBSTACLE_ALERT\n use_refinery = true\n"
      " allowable_ttc = 5\n min_util_cpa_dist = 3\n max_util_cpa_dist = 7\n"
      " pwt_outer_dist = 15\n pwt_inner_dist = 5\n completed_dist = 15\n}\n"
      "Behavior = BHV_Waypoint\n{\n name = home\n pwt = 100\n speed = 1.3\n"
      " radius = 3.0\n nm_radius = 15.0\n point = 150,-130\n lead = 8\n}\n");
  const XYPolygon poly = string_to_poly(ob2);
  MarineSimModel sim;
  sim.params().generation = SimGeneration::Legacy;
  ThrustMap map;
  map.clear();
  map.addPair(100, 5);
  sim.setThrustMap(map);
  sim.setState({61.6, -72.3, 108.8, 0.19, 0});
  MarinePIDController pid;
  MarinePIDConfig c;
  c.yaw = {0.4, 0, 0.1, 0.07, 100};
  c.speed_factor = 20;
  c.helm_stale_time = 0;
  c.nav_stale_time = 0;
  pid.setConfig(c);
  h.mail("OBSTACLE_ALERT", std::string("name=avd_ob_ob_2#poly=") + ob2 + ",label=ob_2#id=ob_2");
  double least = 1e9;
  Actuators act;
  for (int k = 1; k <= 10 * 240; ++k) {  // 240 s at 10 Hz, the helm every 0.25 s
    const double t = k * 0.1;
    const VehicleState s = sim.state();
    if (k % 5 == 0 || k == 1) {
      h.mail("NAV_HEADING", s.heading);
      h.mail("NAV_SPEED", s.speed);
      const auto r = h.stepAt(s.x, s.y, k == 1 ? 0.25 : 0.5);
      if (r.decided) {
        pid.setDesiredHeading(r.decision.at("course"), t);
        pid.setDesiredSpeed(r.decision.at("speed"), t);
      }
    }
    pid.setNavHeading(s.heading, t);
    pid.setNavSpeed(s.speed, t);
    if (auto cmd = pid.step(t)) act = {cmd->thrust, cmd->rudder, 0};
    sim.propagate(0.1, act);
    least = std::min(least, poly.dist_to_poly(sim.state().x, sim.state().y));
  }
  BOOST_TEST(least >= 1.0, "closest approach " << least);  // 3.3 m here, 0 before
  BOOST_TEST(sim.state().x > 100);                         // and on its way home past it
}

BOOST_AUTO_TEST_CASE(a_resolved_obstacle_ends_its_behavior) {
  Helm h(boAlphaBhv());
  h.stepAt(40, -108.5);
  h.mail("OBSTACLE_ALERT", alertFor("ob_3"));
  auto r = h.stepAt(40, -108.5);
  BOOST_TEST(lifeEvent(r, "bname=avd_ob_ob_3"));
  h.mail("OBM_RESOLVED", "ob_9");  // another obstacle's
  r = h.stepAt(40, -108.5);
  BOOST_TEST(postsOf(r, "NOTED_RESOLVED").empty());
  h.mail("OBM_RESOLVED", "ob_3");
  r = h.stepAt(40, -108.5);
  BOOST_TEST(postsOf(r, "NOTED_RESOLVED") == std::vector<std::string>{"ob_3"},
             boost::test_tools::per_element());
  BOOST_TEST(lifeEvent(r, "event=death"));
  // The drawings go with it.
  bool erased = false;
  for (const std::string& v : postsOf(r, "VIEW_POLYGON"))
    erased = erased || v == "pts={0,0:9,0:0,9},active=false,label=ob_3";
  BOOST_TEST(erased);
}

BOOST_AUTO_TEST_CASE(a_static_obstacle_needs_no_manager) {
  Helm h(std::string("Behavior = BHV_AvoidObstacle\n{\n name = rock\n pwt = 300\n polygon = ") +
         kOb3 +
         ",label=rock\n buffer_dist = 3\n pwt_outer_dist = 20\n pwt_inner_dist = 10\n"
         " completed_dist = 25\n allowable_ttc = 5\n}\n"
         "Behavior = BHV_ConstantHeading\n{\n name = east\n heading = 90\n"
         " duration = no-time-limit\n}\n"
         "Behavior = BHV_ConstantSpeed\n{\n name = spd\n speed = 2\n"
         " duration = no-time-limit\n}\n");
  const auto r = h.stepAt(40, -108.5);
  BOOST_REQUIRE(r.decided);
  // Heading on east would enter the rock within 5 s: the course is bent away.
  BOOST_TEST(std::abs(r.decision.at("course") - 90) > 10);
  BOOST_TEST(postsOf(r, "OBM_ALERT_REQUEST").empty());
  bool settings = false;
  for (const std::string& s : postsOf(r, "BHV_SETTINGS"))
    settings = s.rfind(
                   "type=BHV_AvoidObstacle,name=rock,allowable_ttc=5.00,min_util_cpa=3.00,"
                   "max_util_cpa=6.00",
                   0) == 0;
  BOOST_TEST(settings);
}

BOOST_AUTO_TEST_CASE(every_name_loads) {
  for (const char* type : {"BHV_AvoidObstacleV24", "BHV_AvoidObstacleV21", "BHV_AvoidObstacle",
                           "BHV_AvoidObstacleX"}) {
    BOOST_TEST_CONTEXT(type) {
      PluginHelm h(boAlphaBhv(type), courseSpeedDomain(21));
      BOOST_TEST(h.problems().empty());
      h.stepAt(40, -108.5);
      h.mail("OBSTACLE_ALERT", alertFor("ob_3"));
      const auto r = h.stepAt(40, -108.5);
      BOOST_TEST(lifeEvent(r, std::string("btype=") + type + ", event=spawn"));
    }
  }
}
