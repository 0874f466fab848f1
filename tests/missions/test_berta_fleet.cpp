// The original's Berta fleet mission (../shared/fixtures/missions/m2_berta) as shipped,
// launched by its own `launch.sh --nogui --xlaunched` with our programs on PATH (viewer
// included: ours runs headless) in a network namespace of the test's own (tests/missions/
// FleetLaunch), and operated as the original's reference run was
// (../shared/fixtures/logs/m2_berta/HOW.md). Every pShare's input white_list drops the
// vehicles' node reports and broker pings at the shoreside, so the fleet never links, as in
// the original: the shoreside logs no vehicle data and its DEPLOY_ALL moves nobody; poked
// directly, each vehicle loiters around its own polygon. (Without the white_list the fleet
// links and the vehicles meet: test_contact_missions' berta_nowhitelist.)
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <set>

#include "FleetLaunch.h"

using namespace mission_test;

namespace {

const char* kWarp = "20";

std::set<std::string> reportedNames(const std::vector<LogEntry>& log) {
  std::set<std::string> names;
  for (const LogEntry& e : log)
    if (e.val.rfind("NAME=", 0) == 0) names.insert(e.val.substr(5, e.val.find(',') - 5));
  return names;
}

// The vehicle is loitering on its polygon (radius 20 around `centre`): its last 20 positions
// all within 10 m of the circle.
bool loiteringAround(const std::vector<LogEntry>& log, Point centre) {
  const std::vector<Point> t = track(log);
  if (t.size() < 20) return false;
  for (size_t i = t.size() - 20; i < t.size(); ++i)
    if (std::fabs(dist(t[i], centre) - 20) > 10) return false;
  return true;
}

}  // namespace

BOOST_AUTO_TEST_CASE(berta_as_shipped, *boost::unit_test::precondition(namespacesAvailable)) {
  FleetLaunch run("m2_berta", kWarp, {}, [](const std::string&) {});
  BOOST_REQUIRE_MESSAGE(
      run.helmState("LOG_ABE", "PARK", 60) && run.helmState("LOG_BEN", "PARK", 60),
      "the helms never parked");
  run.poke("shoreside",
           "DEPLOY_ALL=true MOOS_MANUAL_OVERRIDE_ALL=false AVOID_ALL=true RETURN_ALL=false "
           "STATION_KEEP_ALL=false");
  // Forty seconds of mission time: the brokers ping every 5 s and would have linked.
  BOOST_CHECK_MESSAGE(!run.helmState("LOG_ABE", "DRIVE", 40.0 / std::stod(kWarp)),
                      "the shoreside's DEPLOY_ALL reached abe through the white list");
  const std::string shore = run.alog("XLOG_SHORESIDE");
  BOOST_REQUIRE(!shore.empty());
  BOOST_TEST(reportedNames(readLog(shore, {"NODE_REPORT"})).empty(),
             "the shoreside heard the vehicles through its white list");
  BOOST_TEST(readLog(shore, {"NODE_BROKER_PING"}).empty());

  run.poke("abe", "DEPLOY=true MOOS_MANUAL_OVERRIDE=false AVOID=true RETURN=false");
  run.poke("ben", "DEPLOY=true MOOS_MANUAL_OVERRIDE=false AVOID=true RETURN=false");
  BOOST_CHECK(run.waitForLog(
      "LOG_ABE", {"NAV_X", "NAV_Y"},
      [](const auto& log) {
        return loiteringAround(log, {0, -75});
      },
      60));
  BOOST_CHECK(run.waitForLog(
      "LOG_BEN", {"NAV_X", "NAV_Y"},
      [](const auto& log) {
        return loiteringAround(log, {125, -50});
      },
      60));
}
