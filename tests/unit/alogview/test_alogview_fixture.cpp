// alogview on the original's Alpha log (../shared/fixtures/logs/alpha_warp10): the frame at a
// time shows the vehicle in its colour where NAV_X/NAV_Y put it, the helm pane has the
// survey behavior active, and the IvP function pane has the function the helm posted.
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "AlogView.h"

namespace {

std::string alphaLog() {
  return std::string(std::getenv("MOOSIVP_SHARED")) +
         "/fixtures/logs/alpha_warp10/alpha_warp10.alog";
}

// The latest value of a numeric variable at or before `t`.
double latest(AlogFileIndex& log, const std::string& var, double t) {
  std::string storage;
  AlogEntry e;
  double v = NAN, value = 0;
  for (const AlogFileIndex::Entry& x : log.scan(var))
    if (x.t <= t && log.entryAt(x.off, storage, e) && numericValue(e, value)) v = value;
  return v;
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_frame_has_the_vehicle_where_nav_x_and_nav_y_say) {
  AlogViewOptions o;
  o.files = {alphaLog()};
  AlogView view(o);
  std::string why;
  std::ostringstream notes;
  BOOST_REQUIRE_MESSAGE(view.open(why, notes), why);
  for (double t : {120.0, 250.0, 400.0}) {
    view.logs().indexUntil(t + 1);
    const double x = latest(view.logs().log(0), "NAV_X", t);
    const double y = latest(view.logs().log(0), "NAV_Y", t);
    BOOST_REQUIRE(std::isfinite(x) && std::isfinite(y));
    const SceneView v{x, y, 0.1};  // 10 pixels a metre, centred on the vehicle
    const Image img = view.frame(t, 200, 200, v);
    BOOST_REQUIRE(!img.empty());
    const uint8_t* c = img.at(100, 100);
    BOOST_TEST((c[0] > 200 && c[1] < 60 && c[2] < 60),
               "at " << t << ": " << int(c[0]) << "," << int(c[1]) << "," << int(c[2]));
    // Ten metres away there is only water.
    const uint8_t* w = img.at(100, 0);
    BOOST_TEST((w[0] == w[1] && w[1] == w[2]), "at " << t);
  }
}

BOOST_AUTO_TEST_CASE(the_helm_and_ipf_panes_show_the_survey) {
  AlogViewOptions o;
  o.files = {alphaLog()};
  AlogView view(o);
  std::string why;
  std::ostringstream notes;
  BOOST_REQUIRE(view.open(why, notes));
  view.seek(200);
  const std::string helm = view.helmJson("alpha");
  BOOST_TEST(helm.find("\"state\":\"DRIVE\"") != std::string::npos, helm);
  BOOST_TEST(helm.find("\"active\":[{\"name\":\"waypt_survey\"") != std::string::npos, helm);
  // The log misses the helm's first, complete summary (pLogger subscribed later), so the
  // idle list never came: the pane shows what was logged.
  BOOST_TEST(helm.find("\"decision\":[[\"speed\",\"1.2\"],[\"course\",") != std::string::npos,
             helm);
  const std::string ipf = view.ipfJson("alpha");
  BOOST_TEST(ipf.find("\"name\":\"waypt_survey\"") != std::string::npos);
  BOOST_TEST(ipf.find("\"collective\":") != std::string::npos);
  BOOST_TEST(ipf.find("\"decision\":{\"speed\":") != std::string::npos, ipf.substr(0, 200));
  // The whole log: its span and what the menus offer.
  view.logs().indexUntil(1e9);
  BOOST_TEST(view.endTime() > 470);
  const std::string replay = view.replayJson(true);
  BOOST_TEST(replay.find("[\"NAV_X\",1]") != std::string::npos);
  BOOST_TEST(replay.find("\"helm\":true,\"ipf\":true") != std::string::npos);
}
