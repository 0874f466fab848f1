// Behaviors configured from the real fixture missions' .bhv files (../shared): a clone
// without ../shared skips this executable.
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "PluginHelm.h"

namespace {

bool contains(const std::vector<std::string>& values, const std::string& part) {
  for (const auto& v : values)
    if (v.find(part) != std::string::npos) return true;
  return false;
}

}  // namespace

// The guide's Alpha mission (fixture alpha.bhv, alpha.moos domain): the helm flies a
// simulated vehicle around the survey polygon and home, as its conditions and flags say.
BOOST_AUTO_TEST_CASE(alpha_mission_flies_survey_then_returns) {
  PluginHelm h(fixtureMissionFile("s1_alpha/alpha.bhv"), courseSpeedDomain(41, true));
  BOOST_REQUIRE(h.loadErrors().empty());
  BOOST_REQUIRE(h.problems().empty());
  const auto regs = h.engine().getRegistrations();
  const std::set<std::string> registered(regs.begin(), regs.end());
  double x = 0, y = -20, heading = 0;
  auto navMail = [&] {
    h.mail("NAV_X", x);
    h.mail("NAV_Y", y);
    h.mail("NAV_HEADING", heading);
  };
  navMail();
  auto r = h.step();
  BOOST_CHECK_EQUAL(r.allstop, "NothingToDo");
  h.mail("DEPLOY", "true");

  std::vector<std::string> stat, info, summary, prev_flags, cinfo;
  double survey_speed = -1, return_speed = -1;
  bool returned = false, completed = false;
  int survey_end = -1;
  for (int i = 0; i < 3000 && !completed; ++i) {
    r = h.step();
    for (const auto& p : r.posts) {
      // The MOOSDB's part: what the helm posts and subscribes to comes back as mail (but,
      // as pHelmIvP does, not the helm's own heartbeat).
      if (registered.count(p.var) && p.var != "IVPHELM_STATE") {
        if (p.is_string)
          h.mail(p.var, p.sval);
        else
          h.mail(p.var, p.dval);
      }
      if (p.var == "WPT_STAT") stat.push_back(p.sval);
      if (p.var == "INFO") info.push_back(p.sval);
      if (p.var == "SUMMARY") summary.push_back(p.sval);
      if (p.var == "PREV") prev_flags.push_back(p.sval);
      if (p.var == "CINFO") cinfo.push_back(p.sval);
      if (p.var == "RETURN" && p.sval == "true") {
        returned = true;
        survey_end = i;
      }
      if (p.var == "MISSION" && p.sval == "complete") completed = true;
    }
    if (!r.decided) continue;
    const double speed = r.decision["speed"];
    heading = r.decision["course"];
    if (!returned)
      survey_speed = speed;
    else if (i > survey_end + 1)
      return_speed = speed;
    x += speed * std::sin(heading * M_PI / 180);
    y += speed * std::cos(heading * M_PI / 180);
    navMail();
  }
  BOOST_CHECK(returned);
  BOOST_CHECK(completed);
  BOOST_CHECK_CLOSE(survey_speed, 1.2, 1e-9);  // use_alt_speed = true, speed_alt = 1.2
  BOOST_CHECK_CLOSE(return_speed, 2.0, 1e-9);
  BOOST_CHECK(std::hypot(x - 0, y + 20) < 8);  // home within the slip radius
  BOOST_CHECK(contains(stat, "vname=alpha,behavior-name=waypt_survey,index=0,hits=0/0,"));
  BOOST_CHECK(contains(stat, "behavior-name=waypt_survey,completed"));
  BOOST_CHECK(contains(stat, "behavior-name=waypt_return,completed"));
  // The original posts the last of the three INFO activeflags, $[SPEED] as the `speed`
  // parameter (3, though speed_alt drives), and PREV on start and on each new point (the
  // first arrival repeats the start's value, which is not posted again).
  BOOST_CHECK((info == std::vector<std::string>{"BHV_Waypoint"}));
  BOOST_REQUIRE(!summary.empty());
  BOOST_CHECK(summary[0].rfind("speed=3,time=", 0) == 0);
  BOOST_CHECK_EQUAL(prev_flags.size(), 5u);
  BOOST_CHECK_EQUAL(cinfo.size(), 1u);
  BOOST_CHECK(h.engine().getConfigProblems().empty());
}
