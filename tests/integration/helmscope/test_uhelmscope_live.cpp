// uHelmScope as a user runs it: a real MOOSDB and pHelmIvP (tests/integration/helm's
// HelmRun), the scope on a pseudo-terminal with the mission file and a variable on its
// command line. The helm is deployed; the scope shows it driving, its behaviors, the scoped
// variables (its own list and the helm's IVPHELM_STATEVARS), and answers its keys.
#include <boost/test/unit_test.hpp>

#include "HelmRun.h"
#include "PtyProcess.h"
#include "TextContains.h"

using namespace helmtest;

using moos::test::contains;

namespace {

// The last screen drawn: each starts by clearing the terminal.
std::string lastScreen(const std::string& out) {
  const size_t clear = out.rfind("\033[2J");
  return clear == std::string::npos ? out : out.substr(clear);
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_scope_shows_the_live_helm_and_answers_its_keys) {
  HelmRun run("", kBhv,
              "ProcessConfig = uHelmScope\n{\n  AppTick = 4\n  CommsTick = 4\n"
              "  var = DESIRED_SPEED\n}\n");
  BOOST_REQUIRE(run.waitFor("DEPLOY", "false"));  // the helm is up
  PtyProcess scope("uHelmScope", {run.moos_path, "--streaming", "MODE", "IVPHELM_STATEVARS"});
  run.client->notify("MOOS_MANUAL_OVERRIDE", "false");
  run.client->notify("DEPLOY", "true");
  BOOST_REQUIRE(run.waitFor("IVPHELM_STATE", "DRIVE"));
  BOOST_REQUIRE_MESSAGE(scope.waitForOutput("uHelmScope Report ===== DRIVE", 15), scope.output());
  BOOST_REQUIRE_MESSAGE(scope.waitForOutput("Behaviors Active: ----- (2)", 15), scope.output());
  std::string s = lastScreen(scope.output());
  BOOST_TEST(contains(s, ")(STREAMING)===== uHelmScope Report ===== DRIVE ("), s);
  BOOST_TEST(contains(s, "Helm Decision: [course,0,359,360] [speed,0,4,21]"), s);
  BOOST_TEST(contains(s, "speed = 1.2"), s);
  BOOST_TEST(contains(s, "course = 135"), s);
  BOOST_TEST(contains(s, "    hdg ["), s);
  BOOST_TEST(contains(s, "    spd ["), s);
  // Scoped: the mission file's var and the command line's, with their values.
  BOOST_TEST(contains(s, "# DESIRED_SPEED "), s);
  BOOST_TEST(scope.waitForOutput("\"ACTIVE\"", 10), lastScreen(scope.output()));
  BOOST_TEST(scope.waitForOutput("\"MODE\"", 10), lastScreen(scope.output()));  // IVPHELM_STATEVARS

  // 'h': the key help, paused.
  scope.mark();
  scope.type("h");
  BOOST_REQUIRE(scope.waitForOutput("Hit 'r' to resume outputs", 10));
  // 'r' resumes; '#' drops the scope section.
  scope.mark();
  scope.type("r");
  BOOST_REQUIRE(scope.waitForOutput("uHelmScope Report", 10));
  scope.mark();
  scope.type("#");
  scope.drain(1.5);
  s = lastScreen(scope.output());
  BOOST_TEST(contains(s, "uHelmScope Report"), s);
  BOOST_TEST(!contains(s, "MOOSDB-SCOPE"), s);
  // 'l': the life events of the two behaviors.
  scope.mark();
  scope.type("l");
  BOOST_REQUIRE(scope.waitForOutput("Life Events", 10));
  scope.drain(1);
  s = lastScreen(scope.output());
  BOOST_TEST(contains(s, "BHV_ConstantSpeed"), s);
  // Space: paused after one more update.
  scope.mark();
  scope.type("d ");
  BOOST_REQUIRE(scope.waitForOutput(")(PAUSED)===== uHelmScope Report", 10));
  scope.mark();
  scope.drain(1.5);
  BOOST_TEST(!contains(scope.output(), "uHelmScope Report"),
             "paused, yet drawn: " << scope.output());
}
