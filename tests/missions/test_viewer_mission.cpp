// The original's Alpha (../shared/fixtures/missions/s1_alpha) run untouched, our
// pMarineViewer in it: the viewer serves its page while the mission runs headless at warp
// 20, the page (headless Chromium) shows the vehicle, its DEPLOY button deploys the
// mission, the vehicle is seen to move and the mission completes; the viewer's own appcast
// carries no configuration warning.
#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <cstdlib>
#include <fstream>
#include <regex>

#include "HeadlessBrowser.h"
#include "MissionHarness.h"

using namespace mission_test;
using moos::test::HeadlessBrowser;

BOOST_AUTO_TEST_CASE(alpha_with_the_viewer_watched_and_deployed_from_a_browser) {
  FixtureRun run("s1_alpha", "20", {});  // nothing left out: the viewer runs too
  // pAntler's children write to its output; the viewer names the port it serves on (9080,
  // or a free one when 9080 is taken).
  BOOST_REQUIRE_MESSAGE(run.antler->waitForOutput("pMarineViewer: serving http://", 30),
                        run.antler->output());
  std::smatch m;
  const std::string out = run.antler->output();
  BOOST_REQUIRE(std::regex_search(out, m, std::regex(R"(serving http://[0-9.]+:(\d+)/)")));
  const std::string url = "http://127.0.0.1:" + std::string(m[1]) + "/";

  run.op->registerVar("IVPHELM_STATE");
  BOOST_REQUIRE_MESSAGE(waitFor(
                            *run.op,
                            [](const CMOOSMsg& msg) {
                              return msg.GetKey() == "IVPHELM_STATE" && msg.GetString() == "PARK";
                            },
                            30),
                        "the helm never reported PARK");

  HeadlessBrowser browser(1280, 800);
  browser.navigate(url);
  // pNodeReporter names the vehicle after the community (s1_alpha_<pid> in this run).
  const std::string vehicle = "pmv.vehicles()['s1_alpha_" + std::to_string(getpid()) + "']";
  BOOST_REQUIRE_MESSAGE(browser.waitUntil("window.pmv && " + vehicle, 20),
                        "page: " << browser.evaluate("JSON.stringify(window.pmv && pmv.stats)")
                                 << "\n"
                                 << run.antler->output());
  const double x0 = browser.evaluateNumber(vehicle + ".x");
  const double y0 = browser.evaluateNumber(vehicle + ".y");
  BOOST_TEST(std::abs(x0) < 2);  // the fixture's start, (0,-20)
  BOOST_TEST(std::abs(y0 + 20) < 2);

  // DEPLOY is the fixture's button_one.
  const std::string label = browser.evaluate("document.getElementById('button-1').textContent");
  BOOST_TEST(label == "\"DEPLOY\"");
  const std::string r = "document.getElementById('button-1').getBoundingClientRect()";
  browser.click(browser.evaluateNumber(r + ".left + " + r + ".width / 2"),
                browser.evaluateNumber(r + ".top + " + r + ".height / 2"));
  // The DB drops a client silent for 5 s, as the operator was while the page was watched: a
  // fresh connection, which gets DEPLOY's current value on registering.
  run.op = connectTo(run.port, "viewer_test_operator");
  BOOST_REQUIRE(run.waitForValue("DEPLOY", "true", 20));

  // Watched moving: more than 30 m from the start on the page.
  BOOST_TEST(browser.waitUntil("Math.hypot(" + vehicle + ".x, " + vehicle + ".y + 20) > 30", 60));
  // The survey's waypoints, posted by the helm once it runs, are on the page.
  BOOST_TEST(
      browser.waitUntil("Array.from(pmv.items().keys()).some(k => k.startsWith('seglist:'))", 30));
  if (const char* dir = std::getenv("VIEWER_SCREENSHOT_DIR"))
    std::ofstream(std::string(dir) + "/alpha_page.png", std::ios::binary) << browser.screenshot();
  run.op = connectTo(run.port, "viewer_test_operator2");
  const bool complete = run.waitForValue("MISSION", "complete", 200);
  BOOST_TEST(complete);

  // The viewer's own appcast in its infocast pane: no configuration warning ("pMarineViewer
  // <appcasts> <config warnings> <run warnings>").
  BOOST_TEST(browser.waitUntil("Array.from(document.querySelectorAll('#apps div')).some(d => "
                               "/^pMarineViewer \\d+ 0 /.test(d.textContent))",
                               20),
             browser.evaluate("document.getElementById('apps').textContent"));
  std::string errors;
  for (const std::string& e : browser.consoleErrors()) errors += e + "\n";
  BOOST_TEST(errors.empty(), errors);

  const auto log = run.finish({"NAV_X", "NAV_Y", "BHV_ERROR", "MISSION", "REGION_INFO"});
  noBehaviorErrors(log);
  bool region_info = false;
  for (const LogEntry& e : log) region_info |= e.var == "REGION_INFO";
  BOOST_TEST(region_info);  // the viewer's REGION_INFO is in the log, for alogview
}
