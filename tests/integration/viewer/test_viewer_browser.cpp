// pMarineViewer as a user meets it: a MOOSDB of the test's own, the viewer and a live app
// (pEchoVar) as processes, the page opened in headless Chromium and driven with real mouse
// events over the DevTools protocol. Each case checks one thing a user would notice.
#include <boost/test/unit_test.hpp>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <memory>
#include <regex>

#include "HeadlessBrowser.h"
#include "LiveMission.h"
#include "NeedsChromium.h"
#include "ServedPort.h"
#include "TestProcess.h"

using namespace moos::test;

namespace {

const char* const kBlocks = R"(
LatOrigin  = 43.825300
LongOrigin = -70.330400

ProcessConfig = pMarineViewer
{
  AppTick    = 10
  CommsTick  = 10
  http_port  = 0
  hash_viewable = true
  appcast_viewable = true
  refresh_mode = streaming
  scope  = DEPLOY
  left_context[return] = RETURN_POINT = points = $[XPOS],$[YPOS]
  left_context[return] = RETURN = true
  button_one = DEPLOY # DEPLOY=true
  button_one = MOOS_MANUAL_OVERRIDE=false # RETURN=false
  button_two = RETURN # RETURN=true
}

ProcessConfig = pEchoVar
{
  AppTick   = 4
  CommsTick = 4
  echo = DEPLOY -> DEPLOY_ECHO
}
)";

// One world for every case: starting Chromium and the apps takes seconds.
struct World {
  MOOSDBProcess db;
  LiveMission mission{db, 1, kBlocks};
  TestProcess viewer{"pMarineViewer", {mission.path}};
  TestProcess echo{"pEchoVar", {mission.path}};
  std::unique_ptr<HeadlessBrowser> browser;
  int http_port = 0;

  World() {
    if (!viewer.waitForOutput("serving http://", 20))
      throw std::runtime_error("pMarineViewer did not serve: " + viewer.errorOutput());
    http_port = servedPort(viewer.output()).value_or(0);
    browser = std::make_unique<HeadlessBrowser>(1280, 800);
    browser->navigate("http://127.0.0.1:" + std::to_string(http_port) + "/");
    if (!browser->waitUntil("window.pmv && pmv.stats.messages > 0", 20))
      throw std::runtime_error("the page got no messages from the viewer");
  }
  // The DB drops a client silent for 5 s, which a watcher is while the test waits on the
  // page: a watcher idle for 3 s is replaced by a fresh one (registering brings each
  // variable's current value), and waits send a heartbeat every second.
  Observer& obs() {
    const auto now = std::chrono::steady_clock::now();
    if (!obs_ || now - last_use_ > std::chrono::seconds(3))
      obs_ = std::make_unique<Observer>(db.port(), "viewer_watch_" + std::to_string(++watchers_),
                                        std::vector<std::string>{"DEPLOY", "RETURN", "RETURN_POINT",
                                                                 "MVIEWER_LCLICK", "DEPLOY_ECHO"});
    last_use_ = now;
    return *obs_;
  }
  bool waitFor(const std::function<bool(Observer&)>& done, double timeout_s) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < end) {
      Observer& o = obs();
      if (o.waitFor([&] { return done(o); }, 1.0)) return true;
      o.client().timing();
    }
    return false;
  }
  bool waitForValue(const std::string& var, const std::string& value, double timeout_s) {
    return waitFor([&](Observer& o) { return o.latest(var) == value; }, timeout_s);
  }
  std::unique_ptr<Observer> obs_;
  std::chrono::steady_clock::time_point last_use_;
  int watchers_ = 0;

  void report(const std::string& name, double x, double y, double hdg) {
    obs().client().notify("NODE_REPORT_LOCAL", "NAME=" + name + ",X=" + std::to_string(x) +
                                                   ",Y=" + std::to_string(y) +
                                                   ",HDG=" + std::to_string(hdg) +
                                                   ",SPD=1.5,TYPE=kayak,MODE=MODE@ACTIVE:SURVEYING,"
                                                   "LENGTH=4");
  }
  // Page coordinates of a local point (the canvas starts below the menu, right of the panes).
  std::pair<double, double> pagePoint(double x, double y) {
    const double px = browser->evaluateNumber(
        "pmv.toScreen(" + std::to_string(x) + "," + std::to_string(y) +
        ")[0] + document.getElementById('map').getBoundingClientRect().left");
    const double py = browser->evaluateNumber(
        "pmv.toScreen(" + std::to_string(x) + "," + std::to_string(y) +
        ")[1] + document.getElementById('map').getBoundingClientRect().top");
    return {px, py};
  }
  std::pair<double, double> elementCentre(const std::string& selector) {
    const std::string r = "document.querySelector(\"" + selector + "\").getBoundingClientRect()";
    return {browser->evaluateNumber(r + ".left + " + r + ".width / 2"),
            browser->evaluateNumber(r + ".top + " + r + ".height / 2")};
  }
};

World& world() {
  static World w;
  return w;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(browser, *boost::unit_test::precondition(NeedsChromium()))

BOOST_AUTO_TEST_CASE(the_page_loads_with_no_console_errors) {
  World& w = world();
  BOOST_TEST(w.browser->evaluate("document.title").find("pMarineViewer") != std::string::npos);
  BOOST_TEST(w.browser->evaluate("document.getElementById('conn').textContent") == "\"live\"");
  BOOST_TEST(w.browser->evaluate("document.querySelectorAll('#buttons button').length") == "2");
  std::string errors;
  for (const std::string& e : w.browser->consoleErrors()) errors += e + "\n";
  BOOST_TEST(errors.empty(), errors);
  BOOST_TEST(w.browser->evaluate("pmv.stats.errors.length") == "0");
}

BOOST_AUTO_TEST_CASE(a_vehicle_appears_where_the_moosdb_says_and_moves) {
  World& w = world();
  w.report("alpha", 30, -40, 45);
  BOOST_REQUIRE_MESSAGE(w.browser->waitUntil("pmv.vehicles().alpha", 10),
                        "viewer:\n"
                            << w.viewer.output() << w.viewer.errorOutput()
                            << "\npage: " << w.browser->evaluate("JSON.stringify(pmv.stats)"));
  BOOST_TEST(w.browser->evaluateNumber("pmv.vehicles().alpha.x") == 30);
  BOOST_TEST(w.browser->evaluateNumber("pmv.vehicles().alpha.y") == -40);
  BOOST_TEST(w.browser->evaluate("pmv.vehicles().alpha.color") == "\"#ff0000\"");  // active: red
  // The data fields show the active vehicle.
  BOOST_TEST(w.browser->waitUntil("document.getElementById('f-vname').textContent == 'alpha'", 5));
  // On the canvas: the pixel at the vehicle's place is red.
  const std::string pixel =
      "(() => { const s = pmv.toScreen(pmv.vehicles().alpha.x, pmv.vehicles().alpha.y);"
      " const d = document.getElementById('map').getContext('2d').getImageData(s[0], s[1], 1, "
      "1).data;"
      " return d[0] > 200 && d[1] < 60 && d[2] < 60; })()";
  BOOST_TEST(w.browser->waitUntil(pixel, 5));
  w.report("alpha", 50, -20, 45);
  BOOST_TEST(
      w.browser->waitUntil("pmv.vehicles().alpha.x == 50 && pmv.vehicles().alpha.y == -20", 10));
  BOOST_TEST(w.browser->waitUntil("pmv.items().get('trail:alpha').p[0].p.length >= 4", 5),
             w.browser->evaluate("JSON.stringify(pmv.items().get('trail:alpha'))"));
}

BOOST_AUTO_TEST_CASE(a_click_on_the_deploy_button_posts_deploy_true) {
  World& w = world();
  auto [x, y] = w.elementCentre("#button-1");
  w.browser->click(x, y);
  BOOST_REQUIRE_MESSAGE(
      w.waitForValue("DEPLOY", "true", 10),
      "page posted: " << w.browser->evaluate("JSON.stringify(pmv.stats)") << " at " << x << "," << y
                      << ": "
                      << w.browser->evaluate("document.elementFromPoint(" + std::to_string(x) +
                                             "," + std::to_string(y) + ").outerHTML"));
  BOOST_TEST(w.waitForValue("RETURN", "false", 10));
  // The live app saw it too.
  BOOST_TEST(w.waitForValue("DEPLOY_ECHO", "true", 10));
}

BOOST_AUTO_TEST_CASE(a_left_click_posts_the_clicked_coordinates) {
  World& w = world();
  auto [px, py] = w.pagePoint(10, -30);
  w.browser->click(px, py);
  BOOST_REQUIRE(w.waitFor([](Observer& o) { return !o.on("RETURN_POINT").empty(); }, 10));
  const std::string v = w.obs().latest("RETURN_POINT");
  std::smatch m;
  BOOST_REQUIRE_MESSAGE(std::regex_match(v, m, std::regex(R"(points = (-?[0-9.]+),(-?[0-9.]+))")),
                        v);
  const double mpp = w.browser->evaluateNumber("pmv.view().mpp");
  BOOST_TEST(std::fabs(std::stod(m[1]) - 10) <= mpp + 0.1, v);
  BOOST_TEST(std::fabs(std::stod(m[2]) + 30) <= mpp + 0.1, v);
  BOOST_TEST(w.waitForValue("RETURN", "true", 10));
  BOOST_TEST(w.waitFor(
                 [](Observer& o) {
                   return o.latest("MVIEWER_LCLICK").find("vname=alpha,counter=1") !=
                          std::string::npos;
                 },
                 10),
             w.obs().latest("MVIEWER_LCLICK"));
}

BOOST_AUTO_TEST_CASE(the_appcast_pane_shows_a_live_apps_report) {
  World& w = world();
  // Nodes pane: the community; apps pane: pEchoVar once its appcast came.
  BOOST_REQUIRE(
      w.browser->waitUntil("Array.from(document.querySelectorAll('#apps div')).some(d => "
                           "d.textContent.startsWith('pEchoVar'))",
                           15));
  w.browser->evaluate(
      "Array.from(document.querySelectorAll('#apps div')).find(d => "
      "d.textContent.startsWith('pEchoVar'))"
      ".setAttribute('id', 'echo-row')");
  auto [x, y] = w.elementCentre("#echo-row");
  w.browser->click(x, y);
  BOOST_REQUIRE(w.browser->waitUntil("pmv.report().includes('pEchoVar')", 10));
  // The report refreshes: the echo of DEPLOY is in it.
  BOOST_TEST(w.browser->waitUntil("pmv.report().includes('DEPLOY_ECHO')", 10),
             w.browser->evaluate("pmv.report()"));
  if (const char* dir = std::getenv("VIEWER_SCREENSHOT_DIR"))
    std::ofstream(std::string(dir) + "/viewer_page.png", std::ios::binary)
        << w.browser->screenshot();
}

BOOST_AUTO_TEST_CASE(the_snapshot_is_the_current_view_rendered_with_osmesa) {
  World& w = world();
  const std::string js =
      "fetch('/snapshot.png?w=400&h=300').then(r => r.arrayBuffer()).then(b => new Uint8Array(b))"
      ".then(a => { window.snap = [a.length, a[1], a[2], a[3]]; })";
  w.browser->evaluate(js);
  BOOST_REQUIRE(w.browser->waitUntil("window.snap", 10));
  BOOST_TEST(w.browser->evaluate(
                 "window.snap.slice(1).map(c => String.fromCharCode(c)).join('')") == "\"PNG\"");
  BOOST_TEST(w.browser->evaluateNumber("window.snap[0]") > 1000);
}

BOOST_AUTO_TEST_SUITE_END()
