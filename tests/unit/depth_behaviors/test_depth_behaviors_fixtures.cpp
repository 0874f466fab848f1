// The depth behaviors configured from the Delta mission's own delta.bhv (../shared): a
// clone without ../shared skips this executable.
#include <boost/test/unit_test.hpp>
#include <string>

#include "DepthHelm.h"
#include "PluginHelm.h"

namespace {

std::string deltaFile() { return fixtureMissionFile("s4_delta/delta.bhv"); }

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

}  // namespace

// Delta: ConstantDepth asks for 50 m at pwt 100; MaxDepth (7 m, tolerance 1, pwt 200) wins.
BOOST_AUTO_TEST_CASE(delta_max_depth_caps_constant_depth) {
  PluginHelm h(deltaModes() + deltaBlock("BHV_MaxDepth") + deltaBlock("BHV_ConstantDepth"),
               depthDomain(false));
  BOOST_REQUIRE_MESSAGE(h.problems().empty(), h.problems().front());
  h.mail("DEPLOY", "true");
  const auto r = h.step();
  BOOST_REQUIRE(r.decided);
  // Every depth down to 7 m ties for ConstantDepth (flat above 30 m); the deepest wins, as
  // in the original's log (DESIRED_DEPTH 7).
  BOOST_CHECK_EQUAL(r.decision.at("depth"), 7);
  // Without the limit the same helm dives to 50 m.
  PluginHelm free(deltaModes() + deltaBlock("BHV_ConstantDepth"), depthDomain(false));
  free.mail("DEPLOY", "true");
  BOOST_CHECK_EQUAL(free.step().decision.at("depth"), 50);
}

// Delta: every 120 s the vehicle surfaces at 1 m/s, waits for GPS_UPDATE_RECEIVED and
// dives back to the ConstantDepth 50 m.
BOOST_AUTO_TEST_CASE(delta_periodic_surface_cycle) {
  PluginHelm h(
      deltaModes() + deltaBlock("BHV_PeriodicSurface") + deltaBlock("BHV_ConstantDepth") + kSpeed2,
      depthDomain(true));
  BOOST_REQUIRE_MESSAGE(h.problems().empty(), h.problems().front());
  h.mail("DEPLOY", "true");
  h.mail("NAV_DEPTH", 50.0);
  h.mail("NAV_SPEED", 2.0);
  h.mail("GPS_UPDATE_RECEIVED", "RCVD_0");  // a fix from before: not the awaited one
  HelmIterationResult r = h.step();         // t=1, the period clock starts
  BOOST_CHECK_EQUAL(lastPost(r, "PENDING_SURFACE"), "120");
  BOOST_CHECK_EQUAL(r.decision.at("depth"), 50);
  BOOST_CHECK_CLOSE(r.decision.at("speed"), 2, 1e-9);
  for (int t = 2; t <= 120; ++t) r = h.step();
  BOOST_CHECK_EQUAL(lastPost(r, "PENDING_SURFACE"), "1");
  BOOST_CHECK_EQUAL(r.decision.at("depth"), 50);
  r = h.step();  // t=121: the period is over
  BOOST_CHECK_EQUAL(r.decision.at("depth"), 0);
  BOOST_CHECK_CLOSE(r.decision.at("speed"), 1.0, 1e-9);  // ascent_speed, fullspeed grade
  BOOST_CHECK_EQUAL(lastPost(r, "PENDING_SURFACE"), "0");
  h.mail("NAV_DEPTH", 0.5);  // zero_speed_depth reached
  r = h.step();              // t=122
  BOOST_CHECK_EQUAL(r.decision.at("depth"), 0);
  BOOST_CHECK_EQUAL(r.decision.at("speed"), 0);
  for (int t = 123; t <= 126; ++t) r = h.step();
  BOOST_CHECK_EQUAL(lastPost(r, "TIME_AT_SURFACE"), "4");
  h.mail("GPS_UPDATE_RECEIVED", "RCVD_1");
  r = h.step();  // t=127: the fix
  BOOST_CHECK_EQUAL(lastPost(r, "TIME_AT_SURFACE"), "0");
  BOOST_CHECK_EQUAL(lastPost(r, "PENDING_SURFACE"), "120");
  BOOST_CHECK_EQUAL(r.decision.at("depth"), 50);
}

// The clock runs while PSURFACE is false; the ascent waits for it (ASCENDING_BLOCKED), and
// without a fix the vehicle leaves the surface after max_time_at_surface (60 s).
BOOST_AUTO_TEST_CASE(delta_periodic_surface_blocked_then_gives_up) {
  PluginHelm h(
      deltaModes() + deltaBlock("BHV_PeriodicSurface") + deltaBlock("BHV_ConstantDepth") + kSpeed2,
      depthDomain(true));
  h.mail("DEPLOY", "true");
  h.mail("PSURFACE", "false");
  h.mail("NAV_DEPTH", 50.0);
  HelmIterationResult r;
  std::string pending;
  for (int t = 1; t <= 130; ++t) {
    r = h.step();
    if (!lastPost(r, "PENDING_SURFACE").empty()) pending = lastPost(r, "PENDING_SURFACE");
  }
  BOOST_CHECK_EQUAL(r.decision.at("depth"), 50);
  BOOST_CHECK_EQUAL(pending, "0");
  h.mail("PSURFACE", "true");
  r = h.step();  // t=131
  BOOST_CHECK_EQUAL(r.decision.at("depth"), 0);
  h.mail("NAV_DEPTH", 0.0);
  for (int t = 132; t <= 191; ++t) r = h.step();  // at the surface from t=132
  BOOST_CHECK_EQUAL(lastPost(r, "TIME_AT_SURFACE"), "59");
  BOOST_CHECK_EQUAL(r.decision.at("depth"), 0);
  r = h.step();  // t=192: 60 s without a fix
  BOOST_CHECK_EQUAL(lastPost(r, "PENDING_SURFACE"), "120");
  BOOST_CHECK_EQUAL(r.decision.at("depth"), 50);
}
