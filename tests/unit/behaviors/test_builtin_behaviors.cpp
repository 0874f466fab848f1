#include <boost/test/unit_test.hpp>
#include <cmath>
#include <cstdlib>
#include <memory>

#include "BehaviorFileReader.h"
#include "BehaviorLibraryLoader.h"
#include "HelmEngine.h"
#include "PluginHelm.h"

namespace {

// A helm in DRIVE over course x speed x depth, with this build's behavior libraries, all of
// which load, configured cleanly.
struct Helm : PluginHelm {
  explicit Helm(const std::string& bhv, unsigned int speed_points = 21)
      : PluginHelm(bhv, courseSpeedDomain(speed_points, true)) {
    const std::string first_error = loadErrors().empty() ? "" : loadErrors().front();
    BOOST_REQUIRE_MESSAGE(loadErrors().empty(), first_error);
    for (const auto& p : problems()) BOOST_ERROR(p);
  }
};

}  // namespace

BOOST_AUTO_TEST_CASE(constant_heading_and_speed_drive) {
  Helm h(
      "Behavior = BHV_ConstantHeading\n{\n name = hdg\n heading = 190\n duration = no-time-limit\n"
      " heading_mismatch_var = HDG_DIFF\n}\n"
      "Behavior = BHV_ConstantSpeed\n{\n name = spd\n speed = 1.2\n duration = no-time-limit\n"
      " speed_mismatch_var = SPD_DIFF\n}\n");
  h.mail("NAV_HEADING", 170.0);
  auto r = h.step();
  BOOST_REQUIRE(r.decided);
  BOOST_CHECK_CLOSE(r.decision["course"], 190, 1e-9);
  BOOST_CHECK_CLOSE(r.decision["speed"], 1.2, 1e-9);
  BOOST_CHECK(r.decision.count("depth") == 0);  // optional, nobody decides it
  BOOST_CHECK((postsOf(r, "HDG_DIFF") == std::vector<std::string>{"20"}));
  BOOST_CHECK(postsOf(r, "SPD_DIFF").empty());  // no NAV_SPEED yet
  BOOST_CHECK((postsOf(r, "DESIRED_HEADING") == std::vector<std::string>{"190"}));
  // Wrapped mismatch: 190 desired, 350 observed is -160, not +200.
  h.mail("NAV_HEADING", 350.0);
  r = h.step();
  BOOST_CHECK((postsOf(r, "HDG_DIFF") == std::vector<std::string>{"-160"}));
}

BOOST_AUTO_TEST_CASE(constant_heading_complete_thresh_and_default_duration) {
  Helm h(
      "Behavior = BHV_ConstantHeading\n{\n name = hdg\n heading = 90\n duration = no-time-limit\n"
      " complete_thresh = 5\n endflag = TURNED = true\n}\n"
      "Behavior = BHV_ConstantSpeed\n{\n name = spd\n speed = 2\n endflag = SPD_DONE = true\n}\n");
  h.mail("NAV_HEADING", 10.0);
  auto r = h.step();
  BOOST_CHECK(r.decided);
  BOOST_CHECK(postsOf(r, "TURNED").empty());
  // duration unset means 0: the speed behavior completes at its next turn.
  r = h.step();
  BOOST_CHECK((postsOf(r, "SPD_DONE") == std::vector<std::string>{"true"}));
  h.mail("NAV_HEADING", 88.0);
  r = h.step();
  BOOST_CHECK((postsOf(r, "TURNED") == std::vector<std::string>{"true"}));
  BOOST_CHECK(h.engine().getBehaviorNames().empty());
}

BOOST_AUTO_TEST_CASE(constant_depth) {
  Helm h(
      "Behavior = BHV_ConstantDepth\n{\n name = dep\n depth = 15\n duration = no-time-limit\n}\n"
      "Behavior = BHV_ConstantSpeed\n{\n name = spd\n speed = 1\n duration = no-time-limit\n}\n"
      "Behavior = BHV_ConstantHeading\n{\n name = hdg\n heading = 45\n duration = "
      "no-time-limit\n}\n");
  auto r = h.step();
  BOOST_REQUIRE(r.decided);
  BOOST_CHECK_CLOSE(r.decision["depth"], 15, 1e-9);
  BOOST_CHECK((postsOf(r, "DESIRED_DEPTH") == std::vector<std::string>{"15"}));
}

BOOST_AUTO_TEST_CASE(bad_parameter_is_malconfig) {
  BehaviorRegistry registry;
  LibraryLoadReport report;
  loadBehaviorDirectory(std::getenv("IVP_BEHAVIOR_DIRS"), registry, report);
  HelmOptions o;
  o.domain.addDomain("speed", 0, 4, 21);
  HelmEngine engine(o, registry);
  BehaviorFile file;
  BehaviorFileReader(file).readText(
      "Behavior = BHV_ConstantSpeed\n{\n name = s\n speed = fast\n}\n", "b.bhv");
  engine.configure(file);
  BOOST_REQUIRE_EQUAL(engine.getConfigProblems().size(), 1u);
  BOOST_CHECK_EQUAL(engine.getConfigProblems()[0], "b.bhv: Line 4: speed = fast");
}

// Guide Listing 36.17: runflags when the wait starts, endflag after the duration.
BOOST_AUTO_TEST_CASE(timer_flags_and_times) {
  Helm h(
      "Behavior = BHV_Timer\n{\n name = bhv_timer\n condition = WAIT_REQUEST=true\n"
      " duration = 3\n idleflag = WAITING=false\n runflag = WAITING=true\n"
      " runflag = WAITED=false\n endflag = WAITED=true\n updates = TIMER_UPDATES\n}\n");
  auto r = h.step();
  BOOST_CHECK((postsOf(r, "WAITING") == std::vector<std::string>{"false"}));
  BOOST_CHECK_EQUAL(r.allstop, "NothingToDo");
  h.mail("WAIT_REQUEST", "true");
  r = h.step();  // t=2: clock starts
  BOOST_CHECK((postsOf(r, "WAITING") == std::vector<std::string>{"true"}));
  BOOST_CHECK((postsOf(r, "WAITED") == std::vector<std::string>{"false"}));
  BOOST_CHECK(postsOf(r, "BHV_IPF").empty());  // never active
  h.step();
  h.step();
  r = h.step();  // t=5: 3 s of running
  BOOST_CHECK((postsOf(r, "WAITED") == std::vector<std::string>{"true"}));
  BOOST_CHECK(h.engine().getBehaviorNames().empty());

  Helm u(
      "Behavior = BHV_Timer\n{\n name = t\n duration = 100\n updates = TIMER_UPDATES\n"
      " endflag = DONE = 1\n}\n");
  r = u.step();
  BOOST_CHECK((postsOf(r, "TIMER_RUNNING") == std::vector<std::string>{"0"}));
  r = u.step();
  BOOST_CHECK((postsOf(r, "TIMER_RUNNING") == std::vector<std::string>{"1"}));
  u.mail("TIMER_UPDATES", "duration = 1");
  r = u.step();
  BOOST_CHECK((postsOf(r, "DONE") == std::vector<std::string>{"1"}));
}
