// The other classic example missions (guide ch. 6.4.3, 17, 18), run from the real fixture
// files of ../shared/fixtures/missions with only the viewer's Run line left out: pAntler
// overloads port, community and warp on its own copy, and the test plays the operator
// (the viewer's buttons are pokes). The verdict comes from the DB while it runs and from
// the .alog afterwards.
#define BOOST_TEST_MODULE fixture_missions
#include <boost/test/unit_test.hpp>

#include <unistd.h>

#include <cmath>
#include <string>
#include <vector>

#include "MissionHarness.h"

using namespace mission_test;

namespace {

struct Point {
  double x = 0, y = 0;
};

double dist(Point a, Point b) { return std::hypot(a.x - b.x, a.y - b.y); }

// The vehicle's track from the log's NAV_X/NAV_Y pairs.
std::vector<Point> track(const std::vector<LogEntry>& log) {
  std::vector<Point> out;
  bool have_x = false;
  double x = 0;
  for (const LogEntry& e : log) {
    if (e.var == "NAV_X") {
      x = std::stod(e.val);
      have_x = true;
    } else if (e.var == "NAV_Y" && have_x) {
      out.push_back({x, std::stod(e.val)});
    }
  }
  return out;
}

// Index in `t` from `from` on of the first point within `radius` of `p`, or t.size().
size_t firstNear(const std::vector<Point>& t, size_t from, Point p, double radius) {
  for (size_t i = from; i < t.size(); ++i)
    if (dist(t[i], p) <= radius) return i;
  return t.size();
}

// One fixture mission launched headless in a scratch folder, with an operator connection.
struct FixtureRun {
  FixtureRun(const std::string& mission, const std::string& warp)
      : moos_file(copyFixtureMission(mission, dir.path, {"pMarineViewer"})),
        port(freePort()),
        antler(startAntler(dir.path, moos_file, warp, port,
                           mission + "_" + std::to_string(getpid()))),
        guard{*antler},
        op(connectTo(port, "fixture_test_operator")) {}

  // The helm is up and parked, then the viewer's DEPLOY button.
  void deploy() {
    op->registerVar("IVPHELM_STATE");
    BOOST_REQUIRE_MESSAGE(waitFor(*op, [](const CMOOSMsg& m) {
      return m.GetKey() == "IVPHELM_STATE" && m.GetString() == "PARK";
    }, 30), "the helm never reported PARK");
    poke(launched(), {"DEPLOY=true", "MOOS_MANUAL_OVERRIDE=false", "RETURN=false"});
  }
  // The copy pAntler launched from, with its overloads (port, community, warp).
  std::string launched() const { return dir.path + "/" + moos_file + "++"; }
  bool waitForValue(const std::string& var, const std::string& value, double timeout_s) {
    op->registerVar(var);
    return waitFor(*op, [&](const CMOOSMsg& m) {
      return m.GetKey() == var && m.GetAsString() == value;
    }, timeout_s);
  }
  // Ends the run (pAntler stops every app, pLogger closes its file) and reads the log.
  std::vector<LogEntry> finish(const std::vector<std::string>& vars) {
    op.reset();
    antler->stop(15, 15);
    const std::string alog = findAlog(dir.path);
    BOOST_REQUIRE_MESSAGE(!alog.empty(), "no .alog in " << dir.path);
    return readLog(alog, vars);
  }

  TempDir dir;
  std::string moos_file;
  int port;
  std::unique_ptr<moos::test::TestProcess> antler;
  StopGuard guard;
  std::unique_ptr<moos::test::WireTestClient> op;
};

void noBehaviorErrors(const std::vector<LogEntry>& log) {
  for (const LogEntry& e : log)
    if (e.var == "BHV_ERROR") BOOST_ERROR("BHV_ERROR: " << e.val);
}

}  // namespace

// Bravo (guide ch. 6.4.3): the five-point survey once, then home; the return behavior's
// end flags post RETURN = false and DEPLOY = false.
BOOST_AUTO_TEST_CASE(bravo) {
  FixtureRun run("s2_bravo", "20");
  run.deploy();
  BOOST_REQUIRE_MESSAGE(run.waitForValue("RETURN", "true", 120), "the survey never ended");
  BOOST_REQUIRE_MESSAGE(run.waitForValue("DEPLOY", "false", 60), "the vehicle never got home");
  const auto log = run.finish({"NAV_X", "NAV_Y", "BHV_ERROR"});
  noBehaviorErrors(log);
  const std::vector<Point> t = track(log);
  BOOST_REQUIRE(!t.empty());
  size_t at = 0;
  for (Point p : {Point{60, -40}, Point{60, -160}, Point{150, -160}, Point{180, -100},
                  Point{150, -40}}) {
    at = firstNear(t, at, p, 10.0);  // nm_radius
    BOOST_CHECK_MESSAGE(at < t.size(), "never within 10 m of " << p.x << "," << p.y);
  }
  BOOST_CHECK_MESSAGE(dist(t.back(), Point{0, 0}) <= 8.0,
                      "home at " << t.back().x << "," << t.back().y);
}
