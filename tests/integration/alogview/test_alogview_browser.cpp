// alogview as a user meets it: the program started on a log written here, its replay page
// opened in headless Chromium: the page loads clean, the vehicle is where the log says at
// the slider's time, play moves it, the helm, IPF and VarPlot panes fill.
#include <boost/test/unit_test.hpp>
#include <fstream>
#include <memory>

#include "HeadlessBrowser.h"
#include "NeedsChromium.h"
#include "ServedPort.h"
#include "SyntheticLog.h"
#include "TestProcess.h"

using namespace moos::test;

namespace {

struct World {
  SyntheticLog log;
  std::unique_ptr<TestProcess> alogview;
  std::unique_ptr<HeadlessBrowser> browser;
  int port = 0;

  World() {
    log.post(0.5, "DB_TIME", "MOOSDB_alpha", "0");
    for (int t = 1; t <= 300; ++t) {
      log.report(t, "alpha", t, -20);
      log.post(t, "NAV_X", "uSimMarine", std::to_string(t));
      const std::string ctx = std::to_string(t) + ":waypt";
      log.post(t, "IVPHELM_SUMMARY", "pHelmIvP",
               "iter=" + std::to_string(t) + ",utc_time=" + std::to_string(1000000000 + t) +
                   (t == 1 ? ",ofnum=1,var=speed:2,var=course:90,modes=MODE@ACTIVE,"
                             "active_bhvs=waypt$1000000001$100$1$0$0/0$1$$,idle_bhvs=none"
                           : ""));
      log.post(t, "IVPHELM_STATE", "pHelmIvP", "DRIVE");
      log.post(t, "BHV_IPF", "pHelmIvP:waypt",
               "P,waypt^" + std::to_string(t) + ",1,1,H," + std::to_string(ctx.size()) + "," + ctx +
                   ",2,1,1,100,D,course;0;359;360:speed;0;4;41,G,359,40,F,0,359,0,40,0,2.5,10");
    }
    log.close();
    alogview = std::make_unique<TestProcess>("alogview",
                                             std::vector<std::string>{log.path, "--http_port=0"});
    if (!alogview->waitForOutput("serving http://", 20))
      throw std::runtime_error("alogview did not serve: " + alogview->errorOutput());
    port = servedPort(alogview->output()).value_or(0);
    browser = std::make_unique<HeadlessBrowser>(1280, 900);
    browser->navigate("http://127.0.0.1:" + std::to_string(port) + "/");
    if (!browser->waitUntil("window.alv && alv.state.replay && alv.state.replay.complete", 20))
      throw std::runtime_error("the page got no replay state");
  }
  double vehicleX() { return browser->evaluateNumber("pmv.vehicles().alpha.x"); }
};

World& world() {
  static World w;
  return w;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(alogview_page, *boost::unit_test::precondition(NeedsChromium()))

BOOST_AUTO_TEST_CASE(the_replay_page_loads_with_no_console_errors) {
  World& w = world();
  BOOST_TEST(w.browser->evaluate("document.title").find("alogview") != std::string::npos);
  BOOST_TEST(w.browser->evaluate("!!document.getElementById('rp-slider')") == "true");
  BOOST_TEST(w.browser->evaluateNumber("alv.state.replay.end") == 300);
  std::string errors;
  for (const std::string& e : w.browser->consoleErrors()) errors += e + "\n";
  BOOST_TEST(errors.empty(), errors);
  BOOST_TEST(w.browser->evaluate("pmv.stats.errors.length") == "0");
}

BOOST_AUTO_TEST_CASE(the_vehicle_is_where_the_log_says_at_the_sliders_time) {
  World& w = world();
  w.browser->evaluate("alv.seek(150.5)");
  BOOST_REQUIRE(w.browser->waitUntil("pmv.vehicles().alpha && pmv.vehicles().alpha.x == 150", 10));
  BOOST_TEST(w.browser->evaluateNumber("pmv.vehicles().alpha.y") == -20);
  // The slider follows, and the canvas is red at the vehicle's place (the active one).
  BOOST_TEST(w.browser->waitUntil(
      "Math.abs(Number(document.getElementById('rp-slider').value) - 150.5) < 0.01", 5));
  const std::string pixel =
      "(() => { const s = pmv.toScreen(pmv.vehicles().alpha.x, pmv.vehicles().alpha.y);"
      " const d = document.getElementById('map').getContext('2d').getImageData(s[0], s[1], 1, "
      "1).data;"
      " return d[0] > 200 && d[1] < 60 && d[2] < 60; })()";
  BOOST_TEST(w.browser->waitUntil(pixel, 5));
  // Back in time: the scene is rebuilt.
  w.browser->evaluate("alv.seek(20.2)");
  BOOST_TEST(w.browser->waitUntil("pmv.vehicles().alpha.x == 20", 10));
}

BOOST_AUTO_TEST_CASE(play_moves_the_vehicle_and_the_title_shows_the_warp) {
  World& w = world();
  w.browser->evaluate("alv.seek(30)");
  BOOST_REQUIRE(w.browser->waitUntil("pmv.vehicles().alpha.x == 30", 10));
  // 'a' twice: warp 4, streaming.
  w.browser->evaluate(
      "document.body.dispatchEvent(new KeyboardEvent('keydown', {bubbles: true, key: 'a'}))");
  w.browser->evaluate(
      "document.body.dispatchEvent(new KeyboardEvent('keydown', {bubbles: true, key: 'a'}))");
  BOOST_TEST(w.browser->waitUntil("document.title.includes('Time Warp = 4')", 10),
             w.browser->evaluate("document.title"));
  BOOST_TEST(w.browser->waitUntil("pmv.vehicles().alpha.x >= 36", 10));
  w.browser->evaluate(
      "document.body.dispatchEvent(new KeyboardEvent('keydown', {bubbles: true, key: ' '}))");
  BOOST_TEST(w.browser->waitUntil("document.title.includes('PAUSED')", 10));
  const double x = w.vehicleX();
  w.browser->evaluate(
      "document.body.dispatchEvent(new KeyboardEvent('keydown', {bubbles: true, key: ']'}))");
  BOOST_TEST(w.browser->waitUntil("pmv.vehicles().alpha.x >= " + std::to_string(x + 1), 10));
}

BOOST_AUTO_TEST_CASE(the_helm_ipf_and_variable_panes_fill) {
  World& w = world();
  w.browser->evaluate("alv.seek(100.5)");
  w.browser->evaluate("alv.helm('alpha')");
  BOOST_TEST(w.browser->waitUntil(
                 "document.getElementById('pane-helm').textContent.includes('waypt [')", 10),
             w.browser->evaluate("document.getElementById('pane-helm').textContent"));
  BOOST_TEST(w.browser->evaluate("document.getElementById('pane-helm').textContent")
                 .find("Iteration: 100") != std::string::npos);
  w.browser->evaluate("alv.ipf('alpha')");
  BOOST_REQUIRE(w.browser->waitUntil("alv.state.ipf && alv.state.ipf.iter == 100", 10));
  BOOST_TEST(w.browser->evaluateNumber("alv.state.ipf.collective.max") == 11000);
  // The surface is drawn: the IPF canvas has colored pixels.
  BOOST_TEST(w.browser->waitUntil(
      "(() => { const c = document.getElementById('ipf-canvas'); const d = c.getContext('2d')"
      ".getImageData(0, 0, c.width, c.height).data; let n = 0; for (let i = 0; i < d.length; i += "
      "4)"
      " if (d[i] > 150 && d[i + 1] < 80) n++; return n > 200; })()",
      5));
  w.browser->evaluate("alv.vars('alpha', 'NAV_X')");
  BOOST_TEST(w.browser->waitUntil("alv.state.vars && alv.state.vars.past.length == 25", 10));
  BOOST_TEST(w.browser->evaluate("alv.state.vars.past[24][5]") == "\"100\"");
  BOOST_TEST(w.browser->evaluate("alv.state.vars.future[0][5]") == "\"101\"");
  w.browser->evaluate("alv.plot('left', 'alpha', 'NAV_X')");
  BOOST_TEST(w.browser->waitUntil("alv.state.plots.left && alv.state.plots.left.max == 300", 10));
  if (const char* dir = std::getenv("VIEWER_SCREENSHOT_DIR"))
    std::ofstream(std::string(dir) + "/alogview_page.png", std::ios::binary)
        << w.browser->screenshot();
}

BOOST_AUTO_TEST_SUITE_END()
