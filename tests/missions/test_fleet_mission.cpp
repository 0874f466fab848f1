// Our fleet mission (missions/m1_fleet): a shoreside and two vehicles, three MOOS communities
// on this host linked by pShare (LCM tcpq through the run's own pShareHub) and the uField
// brokers, run by its launch.sh headless at warp 20 on free ports. pMissionEval on the
// shoreside must grade it pass, and the three logs must show the fleet working: both
// vehicles' node reports at the shoreside, the shoreside's DEPLOY_ALL reaching both helms,
// each vehicle's survey in order and its arrival home.
#include <boost/test/unit_test.hpp>
#include <set>
#include <string>
#include <vector>

#include "MissionHarness.h"

using namespace mission_test;

namespace {

struct Vehicle {
  std::string name;
  std::vector<std::string> survey;
  Point home;
};

}  // namespace

BOOST_AUTO_TEST_CASE(fleet) {
  TempDir dir;
  runLaunch("m1_fleet", dir.path, "20", 240);
  BOOST_TEST(slurp(dir.path + "/results.txt").find("grade=pass") != std::string::npos);

  const std::string shore = findAlog(dir.path, "XLOG_SHORESIDE");
  BOOST_REQUIRE_MESSAGE(!shore.empty(), "no shoreside .alog in " << dir.path);
  std::set<std::string> reported;
  bool deploy_all = false;
  for (const LogEntry& e : readLog(shore, {"NODE_REPORT", "DEPLOY_ALL", "UFSB_NODE_COUNT"})) {
    if (e.var == "NODE_REPORT" && e.val.rfind("NAME=", 0) == 0)
      reported.insert(e.val.substr(5, e.val.find(',') - 5));
    if (e.var == "DEPLOY_ALL" && e.val == "true") deploy_all = true;
  }
  BOOST_TEST((reported == std::set<std::string>{"abe", "ben"}),
             "node reports at the shoreside from " << reported.size() << " vehicles");
  BOOST_TEST(deploy_all);

  for (const Vehicle& v : {Vehicle{"abe", {"20,-30", "20,-100", "60,-100"}, {0, 0}},
                           Vehicle{"ben", {"120,-30", "120,-100", "80,-100"}, {100, 0}}}) {
    BOOST_TEST_CONTEXT(v.name) {
      const std::string alog = findAlog(dir.path, "LOG_" + v.name);
      BOOST_REQUIRE_MESSAGE(!alog.empty(), "no .alog of " << v.name);
      const auto log = readLog(alog, {"DEPLOY", "WPT_HIT", "WPT_HIT_POS", "RETURN_HOME_POS",
                                      "IVPHELM_STATE", "BHV_ERROR"});
      bool deployed = false;
      std::vector<std::string> hits;
      std::string helm_state;
      int homecomings = 0;
      for (const LogEntry& e : log) {
        if (e.var == "DEPLOY" && e.val == "true") deployed = true;  // only the bridge posts it
        if (e.var == "WPT_HIT") hits.push_back(e.val);
        if (e.var == "WPT_HIT_POS")
          BOOST_TEST(dist(parsePoint(hits.back()), parsePoint(e.val)) <= 10.0,
                     "hit " << hits.back() << " at " << e.val);
        if (e.var == "RETURN_HOME_POS") {
          ++homecomings;
          BOOST_TEST(dist(v.home, parsePoint(e.val)) <= 8.0, "home at " << e.val);
        }
        if (e.var == "IVPHELM_STATE") helm_state = e.val;
        if (e.var == "BHV_ERROR") BOOST_ERROR("BHV_ERROR: " << e.val);
      }
      BOOST_TEST(deployed, "DEPLOY = true from the shoreside never arrived");
      BOOST_TEST(hits == v.survey, boost::test_tools::per_element());
      BOOST_TEST(homecomings == 1);
      BOOST_TEST(helm_state == "DRIVE");
    }
  }
}
