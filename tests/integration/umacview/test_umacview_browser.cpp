// uMACView as a user meets it: a MOOSDB, a live app (pEchoVar) and uMACView as processes,
// its page in headless Chromium: the nodes and apps panes fill, a click on an app shows its
// appcast, which refreshes.
#include <boost/test/unit_test.hpp>
#include <fstream>

#include "HeadlessBrowser.h"
#include "LiveMission.h"
#include "NeedsChromium.h"
#include "ServedPort.h"
#include "TestProcess.h"

using namespace moos::test;

namespace {

const char* const kBlocks = R"(
ProcessConfig = uMACView
{
  AppTick   = 10
  CommsTick = 10
  http_port = 0
  refresh_mode = streaming
}
ProcessConfig = pEchoVar
{
  AppTick   = 4
  CommsTick = 4
  echo = DEPLOY -> DEPLOY_ECHO
}
)";

}  // namespace

BOOST_AUTO_TEST_CASE(the_page_shows_the_nodes_apps_and_a_live_report,
                     *boost::unit_test::precondition(NeedsChromium())) {
  MOOSDBProcess db;
  LiveMission mission{db, 1, kBlocks};
  TestProcess view{"uMACView", {mission.path}};
  TestProcess echo{"pEchoVar", {mission.path}};
  BOOST_REQUIRE_MESSAGE(view.waitForOutput("serving http://", 20), view.errorOutput());
  const auto port = servedPort(view.output());
  BOOST_REQUIRE(port);
  HeadlessBrowser b(1100, 800);
  b.navigate("http://127.0.0.1:" + std::to_string(*port) + "/");
  BOOST_TEST(b.waitUntil("document.title.includes('uMACView')", 10), b.evaluate("document.title"));
  BOOST_REQUIRE(
      b.waitUntil("Array.from(document.querySelectorAll('#apps div')).some(d => "
                  "d.textContent.startsWith('pEchoVar'))",
                  20));
  BOOST_TEST(b.evaluate("document.querySelectorAll('#nodes div').length") == "2");  // header + node
  // The map is not part of this page.
  BOOST_TEST(b.evaluate("getComputedStyle(document.getElementById('mapwrap')).display") ==
             "\"none\"");
  b.evaluate(
      "Array.from(document.querySelectorAll('#apps div')).find(d => "
      "d.textContent.startsWith('pEchoVar')).click()");
  BOOST_REQUIRE(b.waitUntil("pmv.report().includes('pEchoVar')", 10));
  Observer obs(db.port(), "poker", {});
  obs.client().notify("DEPLOY", "true");
  // The report refreshes: the echo's hit count goes up.
  BOOST_TEST(b.waitUntil("/DEPLOY_ECHO +1 /.test(pmv.report())", 15), b.evaluate("pmv.report()"));
  std::string errors;
  for (const std::string& e : b.consoleErrors()) errors += e + "\n";
  BOOST_TEST(errors.empty(), errors);
  if (const char* dir = std::getenv("VIEWER_SCREENSHOT_DIR"))
    std::ofstream(std::string(dir) + "/umacview_page.png", std::ios::binary) << b.screenshot();
}
