// pMarineViewer's realmcast pane as a user meets it: a MOOSDB of the test's own, our pRealm,
// a live app (pEchoVar) and the viewer with content_mode = realmcast, the page in headless
// Chromium. The user picks pEchoVar's channel and sees pRealm's realmcast of it, with a
// value the test posted; then picks the watch cluster and sees the value in its table.
#include <boost/test/unit_test.hpp>
#include <memory>

#include "HeadlessBrowser.h"
#include "LiveMission.h"
#include "NeedsChromium.h"
#include "ServedPort.h"
#include "TestProcess.h"

using namespace moos::test;

namespace {

const char* const kBlocks = R"(
ProcessConfig = pMarineViewer
{
  AppTick    = 10
  CommsTick  = 10
  http_port  = 0
  content_mode = realmcast
  realmcast_show_source = false
  watch_cluster = key=probe_watch, vars=RC_PROBE
  watch_cluster = key=probe_watch, vars=RC_PROBE_ECHO
}

ProcessConfig = pEchoVar
{
  AppTick   = 4
  CommsTick = 4
  echo = RC_PROBE -> RC_PROBE_ECHO
}

ProcessConfig = pRealm
{
  AppTick   = 10
  CommsTick = 10
}
)";

struct World {
  MOOSDBProcess db;
  LiveMission mission{db, 1, kBlocks};
  TestProcess realm{"pRealm", {mission.path}};
  TestProcess echo{"pEchoVar", {mission.path}};
  TestProcess viewer{"pMarineViewer", {mission.path}};
  std::unique_ptr<HeadlessBrowser> browser;

  World() {
    if (!viewer.waitForOutput("serving http://", 20))
      throw std::runtime_error("pMarineViewer did not serve: " + viewer.errorOutput());
    const int port = servedPort(viewer.output()).value_or(0);
    browser = std::make_unique<HeadlessBrowser>(1280, 800);
    browser->navigate("http://127.0.0.1:" + std::to_string(port) + "/");
    if (!browser->waitUntil("window.pmv && pmv.realmcast()", 20))
      throw std::runtime_error("the page got no realmcast pane from the viewer");
  }
  void post(const std::string& var, const std::string& value) {
    Observer o(db.port(), "realm_poster", {});
    o.client().notify(var, value);
    o.client().timing();  // a round trip: the post has reached the DB
  }
  // What the page was last sent, for failure messages.
  std::string pane() { return browser->evaluate("JSON.stringify(pmv.realmcast())"); }
  // Clicks the row of a pane (#nodes or #apps) whose text starts with `name`. The panes are
  // redrawn with each realmcast, so the row is looked up afresh for each coordinate (it is
  // redrawn in the same place).
  bool clickRow(const std::string& pane, const std::string& name) {
    const std::string find = "Array.from(document.querySelectorAll('" + pane +
                             " div')).find(d => d.textContent.startsWith('" + name + "'))";
    if (!browser->waitUntil(find, 20)) return false;
    const std::string r = find + ".getBoundingClientRect()";
    const double x = browser->evaluateNumber("(r => r.left + r.width / 2)(" + r + ")");
    const double y = browser->evaluateNumber("(r => r.top + r.height / 2)(" + r + ")");
    browser->click(x, y);
    return true;
  }
};

World& world() {
  static World w;
  return w;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(realmcast_browser, *boost::unit_test::precondition(NeedsChromium()))

BOOST_AUTO_TEST_CASE(the_realmcast_of_a_chosen_channel_shows_a_value_the_test_posted) {
  World& w = world();
  w.post("RC_PROBE", "probe_value_7731");
  // The nodes pane has the community, the channels pane pEchoVar once pRealm lists it.
  BOOST_REQUIRE_MESSAGE(w.clickRow("#apps", "pEchoVar"), w.pane());
  BOOST_TEST(w.browser->waitUntil("pmv.report().includes('probe_value_7731')", 20), w.pane());
  // pRealm's report of pEchoVar: its subscription, and the echo it published.
  BOOST_TEST(w.browser->waitUntil("pmv.report().includes('RC_PROBE_ECHO')", 10),
             w.browser->evaluate("pmv.report()"));
  // realmcast_show_source = false reached the request: no Source column.
  BOOST_TEST(w.browser->evaluate("pmv.report().includes('Source')") == "false",
             w.browser->evaluate("pmv.report()"));
  // The Source switch turns it on again, in the next realmcast.
  w.browser->evaluate("document.getElementById('rc-realmcast_show_source').click()");
  BOOST_TEST(w.browser->waitUntil("pmv.report().includes('Source')", 10),
             w.browser->evaluate("pmv.report()"));
  BOOST_TEST(w.browser->consoleErrors().empty());
}

BOOST_AUTO_TEST_CASE(the_watch_cluster_shows_the_latest_values_across_nodes) {
  World& w = world();
  BOOST_REQUIRE_MESSAGE(w.clickRow("#nodes", "probe_watch"), w.pane());
  w.post("RC_PROBE", "watched_4410");
  BOOST_TEST(w.browser->waitUntil("pmv.report().includes('watched_4410')", 20),
             w.browser->evaluate("pmv.report()"));
  BOOST_TEST(w.browser->evaluate("pmv.report().includes('RC_PROBE_ECHO')") == "true");
  // "a" switches the panes back to the appcasts.
  w.browser->evaluate("window.dispatchEvent(new KeyboardEvent('keydown', {key: 'a'}))");
  BOOST_TEST(w.browser->waitUntil("pmv.settings().content_mode === 'appcast'", 10));
}

BOOST_AUTO_TEST_SUITE_END()
