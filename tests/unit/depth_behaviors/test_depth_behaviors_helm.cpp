#define BOOST_TEST_MODULE depth_behaviors_helm
#include <boost/test/unit_test.hpp>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>

#include "BehaviorFileReader.h"
#include "BehaviorLibraryLoader.h"
#include "HelmEngine.h"

namespace {

std::string deltaFile() {
  const char* shared = std::getenv("MOOSIVP_SHARED");
  std::ifstream in(std::string(shared ? shared : "../shared") +
                   "/fixtures/missions/s4_delta/delta.bhv");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The Delta mission's initializations and mode declarations: everything before the first
// behavior. DEPLOY=true then gives MODE ACTIVE:LOITERING.
std::string deltaModes() {
  const std::string all = deltaFile();
  return all.substr(0, all.find("Behavior ="));
}

// The `Behavior = <type>` block of the Delta mission's delta.bhv, verbatim.
std::string deltaBlock(const std::string& type) {
  const std::string all = deltaFile();
  const size_t begin = all.find("Behavior = " + type);
  BOOST_REQUIRE(begin != std::string::npos);
  const size_t end = all.find("\n}", begin);
  BOOST_REQUIRE(end != std::string::npos);
  return all.substr(begin, end + 2 - begin) + "\n";
}

// A driving helm over depth (Delta's depth:0:500:501) and, optionally, speed, holding the
// plugins of this build. Each step() is one second.
class DepthHelm {
 public:
  DepthHelm(const std::string& bhv, bool with_speed) {
    LibraryLoadReport report;
    const char* dirs = std::getenv("IVP_BEHAVIOR_DIRS");
    BOOST_REQUIRE(dirs);
    loadBehaviorDirectory(dirs, m_registry, report);
    HelmOptions options;
    options.domain.addDomain("depth", 0, 500, 501);
    if (with_speed) options.domain.addDomain("speed", 0, 4, 41);
    options.start_in_drive = true;
    m_engine = std::make_unique<HelmEngine>(options, m_registry);
    BehaviorFile file;
    BehaviorFileReader(file).readText(bhv, "test.bhv");
    m_engine->configure(file);
  }
  const std::vector<std::string>& problems() const { return m_engine->getConfigProblems(); }
  template <class T>
  void mail(const std::string& var, T value) {
    m_engine->setCurrTime(m_now);
    m_engine->handleMail(var, value);
  }
  HelmIterationResult step() { return m_engine->iterate(++m_now); }

 private:
  BehaviorRegistry m_registry;
  std::unique_ptr<HelmEngine> m_engine;
  double m_now = 0;
};

// The last value posted to `var` in the iteration, "" if none.
std::string posted(const HelmIterationResult& r, const std::string& var) {
  std::string value;
  for (const auto& p : r.posts)
    if (p.var == var) value = p.valueText();
  return value;
}

const std::string kSpeed2 =
    "Behavior = BHV_ConstantSpeed\n{\n name = spd\n speed = 2\n duration = no-time-limit\n}\n";

}  // namespace

// Delta: ConstantDepth asks for 50 m at pwt 100; MaxDepth (7 m, tolerance 1, pwt 200) wins.
BOOST_AUTO_TEST_CASE(delta_max_depth_caps_constant_depth) {
  DepthHelm h(deltaModes() + deltaBlock("BHV_MaxDepth") + deltaBlock("BHV_ConstantDepth"),
              false);
  BOOST_REQUIRE_MESSAGE(h.problems().empty(), h.problems().front());
  h.mail("DEPLOY", "true");
  const auto r = h.step();
  BOOST_REQUIRE(r.decided);
  BOOST_CHECK_LE(r.decision.at("depth"), 7);
  // Without the limit the same helm dives to 50 m.
  DepthHelm free(deltaModes() + deltaBlock("BHV_ConstantDepth"), false);
  free.mail("DEPLOY", "true");
  BOOST_CHECK_EQUAL(free.step().decision.at("depth"), 50);
}

BOOST_AUTO_TEST_CASE(max_depth_slack_posted_only_while_running) {
  DepthHelm h(
      "Behavior = BHV_MaxDepth\n{\n name = md\n condition = GO = true\n max_depth = 80\n"
      " basewidth = 20\n depth_slack_var = DEPTH_SLACK\n}\n"
      "Behavior = BHV_ConstantDepth\n{\n depth = 95\n duration = no-time-limit\n"
      " basewidth = 400\n}\n",
      false);
  BOOST_REQUIRE_MESSAGE(h.problems().empty(), h.problems().front());
  h.mail("NAV_DEPTH", 30.0);
  auto r = h.step();
  BOOST_CHECK_EQUAL(posted(r, "DEPTH_SLACK"), "");
  BOOST_CHECK_EQUAL(r.decision.at("depth"), 95);
  h.mail("GO", "true");
  r = h.step();
  BOOST_CHECK_EQUAL(posted(r, "DEPTH_SLACK"), "50");
  // Equal weights, but the ceiling falls faster past 80 m than the wide peak rises.
  BOOST_CHECK_EQUAL(r.decision.at("depth"), 80);
}

BOOST_AUTO_TEST_CASE(max_depth_configuration_errors) {
  DepthHelm bad("Behavior = BHV_MaxDepth\n{\n max_depth = 7\n tolerance = -1\n}\n", false);
  BOOST_REQUIRE_EQUAL(bad.problems().size(), 1u);
  BOOST_CHECK_EQUAL(bad.problems()[0], "test.bhv:4: tolerance = -1");
  DepthHelm unset("Behavior = BHV_MaxDepth\n{\n name = md\n tolerance = 5\n}\n", false);
  BOOST_REQUIRE(unset.problems().empty());
  const auto r = unset.step();
  BOOST_CHECK_NE(posted(r, "BHV_ERROR").find("max_depth is not set"), std::string::npos);
  BOOST_CHECK(!r.decided);
}

// Delta: every 120 s the vehicle surfaces at 1 m/s, waits for GPS_UPDATE_RECEIVED and
// dives back to the ConstantDepth 50 m.
BOOST_AUTO_TEST_CASE(delta_periodic_surface_cycle) {
  DepthHelm h(deltaModes() + deltaBlock("BHV_PeriodicSurface") +
                  deltaBlock("BHV_ConstantDepth") + kSpeed2,
              true);
  BOOST_REQUIRE_MESSAGE(h.problems().empty(), h.problems().front());
  h.mail("DEPLOY", "true");
  h.mail("NAV_DEPTH", 50.0);
  h.mail("NAV_SPEED", 2.0);
  h.mail("GPS_UPDATE_RECEIVED", "RCVD_0");  // a fix from before: not the awaited one
  HelmIterationResult r = h.step();  // t=1, the period clock starts
  BOOST_CHECK_EQUAL(posted(r, "PENDING_SURFACE"), "120");
  BOOST_CHECK_EQUAL(r.decision.at("depth"), 50);
  BOOST_CHECK_CLOSE(r.decision.at("speed"), 2, 1e-9);
  for (int t = 2; t <= 120; ++t) r = h.step();
  BOOST_CHECK_EQUAL(posted(r, "PENDING_SURFACE"), "1");
  BOOST_CHECK_EQUAL(r.decision.at("depth"), 50);
  r = h.step();  // t=121: the period is over
  BOOST_CHECK_EQUAL(r.decision.at("depth"), 0);
  BOOST_CHECK_CLOSE(r.decision.at("speed"), 1.0, 1e-9);  // ascent_speed, fullspeed grade
  BOOST_CHECK_EQUAL(posted(r, "PENDING_SURFACE"), "0");
  h.mail("NAV_DEPTH", 0.5);  // zero_speed_depth reached
  r = h.step();              // t=122
  BOOST_CHECK_EQUAL(r.decision.at("depth"), 0);
  BOOST_CHECK_EQUAL(r.decision.at("speed"), 0);
  for (int t = 123; t <= 126; ++t) r = h.step();
  BOOST_CHECK_EQUAL(posted(r, "TIME_AT_SURFACE"), "4");
  h.mail("GPS_UPDATE_RECEIVED", "RCVD_1");
  r = h.step();  // t=127: the fix
  BOOST_CHECK_EQUAL(posted(r, "TIME_AT_SURFACE"), "0");
  BOOST_CHECK_EQUAL(posted(r, "PENDING_SURFACE"), "120");
  BOOST_CHECK_EQUAL(r.decision.at("depth"), 50);
}

// The clock runs while PSURFACE is false; the ascent waits for it (ASCENDING_BLOCKED), and
// without a fix the vehicle leaves the surface after max_time_at_surface (60 s).
BOOST_AUTO_TEST_CASE(delta_periodic_surface_blocked_then_gives_up) {
  DepthHelm h(deltaModes() + deltaBlock("BHV_PeriodicSurface") +
                  deltaBlock("BHV_ConstantDepth") + kSpeed2,
              true);
  h.mail("DEPLOY", "true");
  h.mail("PSURFACE", "false");
  h.mail("NAV_DEPTH", 50.0);
  HelmIterationResult r;
  std::string pending;
  for (int t = 1; t <= 130; ++t) {
    r = h.step();
    if (!posted(r, "PENDING_SURFACE").empty()) pending = posted(r, "PENDING_SURFACE");
  }
  BOOST_CHECK_EQUAL(r.decision.at("depth"), 50);
  BOOST_CHECK_EQUAL(pending, "0");
  h.mail("PSURFACE", "true");
  r = h.step();  // t=131
  BOOST_CHECK_EQUAL(r.decision.at("depth"), 0);
  h.mail("NAV_DEPTH", 0.0);
  for (int t = 132; t <= 191; ++t) r = h.step();  // at the surface from t=132
  BOOST_CHECK_EQUAL(posted(r, "TIME_AT_SURFACE"), "59");
  BOOST_CHECK_EQUAL(r.decision.at("depth"), 0);
  r = h.step();  // t=192: 60 s without a fix
  BOOST_CHECK_EQUAL(posted(r, "PENDING_SURFACE"), "120");
  BOOST_CHECK_EQUAL(r.decision.at("depth"), 50);
}

// Linear grade from the depth noted at the outset, with the observed speed as ascent speed,
// and the status variables renamed.
BOOST_AUTO_TEST_CASE(periodic_surface_linear_ascent) {
  DepthHelm h(
      "Behavior = BHV_PeriodicSurface\n{\n name = ps\n pwt = 1000\n period = 0\n"
      " ascent_grade = LINEAR\n zero_speed_depth = 2\n mark_variable = FIX\n"
      " pending_status_var = PS_PENDING\n atsurface_status_var = PS_AT_SURFACE\n}\n" + kSpeed2,
      true);
  BOOST_REQUIRE_MESSAGE(h.problems().empty(), h.problems().front());
  h.mail("NAV_DEPTH", 22.0);
  h.mail("NAV_SPEED", 1.6);
  auto r = h.step();
  BOOST_CHECK_EQUAL(posted(r, "PS_PENDING"), "0");
  BOOST_CHECK_EQUAL(posted(r, "PENDING_SURFACE"), "");
  BOOST_CHECK_EQUAL(r.decision.at("depth"), 0);
  BOOST_CHECK_CLOSE(r.decision.at("speed"), 1.6, 1e-9);
  h.mail("NAV_DEPTH", 12.0);  // half way to zero_speed_depth
  r = h.step();
  BOOST_CHECK_CLOSE(r.decision.at("speed"), 0.8, 1e-9);
  h.mail("NAV_DEPTH", 1.0);
  h.step();
  r = h.step();  // repeated values are filtered, so only the change shows
  BOOST_CHECK_EQUAL(posted(r, "PS_AT_SURFACE"), "1");
  BOOST_CHECK_EQUAL(posted(r, "TIME_AT_SURFACE"), "");
}

BOOST_AUTO_TEST_CASE(periodic_surface_configuration_errors) {
  DepthHelm h("Behavior = BHV_PeriodicSurface\n{\n ascent_grade = steep\n}\n", true);
  BOOST_REQUIRE_EQUAL(h.problems().size(), 1u);
  BOOST_CHECK_EQUAL(h.problems()[0], "test.bhv:3: ascent_grade = steep");
  // The guide's Listing 28.19 writes `period = TIME_AT_SURFACE`: not a number of seconds.
  DepthHelm p("Behavior = BHV_PeriodicSurface\n{\n period = TIME_AT_SURFACE\n}\n", true);
  BOOST_REQUIRE_EQUAL(p.problems().size(), 1u);
  BOOST_CHECK_EQUAL(p.problems()[0], "test.bhv:3: period = TIME_AT_SURFACE");
}
