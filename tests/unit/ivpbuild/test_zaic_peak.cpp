#include <boost/test/unit_test.hpp>
#include <memory>

#include "IvPTestUtils.h"
#include "ZAIC_PEAK.h"

using ivptest::at;

namespace {

IvPDomain heading() {
  IvPDomain d;
  d.addDomain("course", 0, 359, 360);
  return d;
}

}  // namespace

// Figure 24: summit=180, peakwidth=85, basewidth=70, maxutil=150, minutil=25,
// summitdelta=40 on [0,359]: six pieces.
BOOST_AUTO_TEST_CASE(figure_24_values) {
  ZAIC_PEAK z(heading(), "course");
  BOOST_REQUIRE(z.setParams(180, 85, 70, 40, 25, 150));
  std::unique_ptr<IvPFunction> f(z.extractIvPFunction());
  BOOST_REQUIRE(f);
  BOOST_CHECK_EQUAL(f->size(), 6);
  BOOST_CHECK_CLOSE(at(f.get(), 180), 150, 1e-9);
  BOOST_CHECK_CLOSE(at(f.get(), 95), 110, 1e-9);
  BOOST_CHECK_CLOSE(at(f.get(), 265), 110, 1e-9);
  BOOST_CHECK_CLOSE(at(f.get(), 138), 150 - 40 * 42.0 / 85, 1e-9);  // 130.235
  BOOST_CHECK_CLOSE(at(f.get(), 60), 67.5, 1e-9);
  BOOST_CHECK_CLOSE(at(f.get(), 300), 67.5, 1e-9);
  for (double x : {0.0, 24.0, 25.0, 335.0, 336.0, 359.0})
    BOOST_CHECK_CLOSE(at(f.get(), x), 25, 1e-9);
  BOOST_CHECK(z.stateOK());
  BOOST_CHECK_EQUAL(z.getWarnings(), "");
}

// Listing 10.1 (whose parameters are the LEQ example's): the default summitdelta of 50
// applies, with no peakwidth the utility drops from 120 to 70 right off the summit.
BOOST_AUTO_TEST_CASE(listing_10_1) {
  IvPDomain domain;
  domain.addDomain("depth", 0, 600, 601);
  ZAIC_PEAK zaic_peak(domain, "depth");
  zaic_peak.setSummit(150);
  zaic_peak.setMinMaxUtil(20, 120);
  zaic_peak.setBaseWidth(60);
  BOOST_REQUIRE(zaic_peak.stateOK());
  std::unique_ptr<IvPFunction> f(zaic_peak.extractIvPFunction());
  BOOST_REQUIRE(f);
  BOOST_CHECK_CLOSE(at(f.get(), 150), 120, 1e-9);
  BOOST_CHECK_CLOSE(at(f.get(), 180), 20 + 50 * 30.0 / 60, 1e-9);
  BOOST_CHECK_CLOSE(at(f.get(), 120), 45, 1e-9);
  BOOST_CHECK_CLOSE(at(f.get(), 300), 20, 1e-9);
}

// Listing 10.2, both combinations (the domain is not given; [0,1000] holds both peaks).
BOOST_AUTO_TEST_CASE(multi_modal_max_and_sum) {
  IvPDomain d;
  d.addDomain("x", 0, 1000, 1001);
  ZAIC_PEAK zaic(d, "x");
  zaic.setParams(300, 80, 100, 15, 0, 100);
  int index = zaic.addComponent();
  BOOST_CHECK_EQUAL(index, 1);
  zaic.setParams(600, 130, 35, 30, 0, 147, index);
  zaic.setValueWrap(false);
  zaic.setSummitInsist(true);
  std::unique_ptr<IvPFunction> mx(zaic.extractIvPFunction(true));
  std::unique_ptr<IvPFunction> sum(zaic.extractIvPFunction(false));
  std::unique_ptr<IvPFunction> dflt(zaic.extractIvPFunction());
  BOOST_REQUIRE(mx && sum && dflt);
  BOOST_CHECK_CLOSE(at(mx.get(), 450), 117.0 * 15 / 35, 1e-9);          // 50.1429
  BOOST_CHECK_CLOSE(at(sum.get(), 450), 25.5 + 117.0 * 15 / 35, 1e-9);  // 75.6429
  BOOST_CHECK_CLOSE(at(mx.get(), 300), 100, 1e-9);
  BOOST_CHECK_CLOSE(at(sum.get(), 300), 100, 1e-9);
  BOOST_CHECK_CLOSE(at(mx.get(), 600), 147, 1e-9);
  BOOST_CHECK_CLOSE(at(sum.get(), 600), 147, 1e-9);
  BOOST_CHECK_CLOSE(at(mx.get(), 470), 117, 1e-9);
  BOOST_CHECK_CLOSE(at(sum.get(), 470), 125.5, 1e-9);
  BOOST_CHECK_CLOSE(at(dflt.get(), 450), at(mx.get(), 450), 1e-12);
}

BOOST_AUTO_TEST_CASE(setter_rules) {
  ZAIC_PEAK z(heading(), "course");
  BOOST_CHECK(z.setSummit(550));  // clipped, with a warning, not fatal
  BOOST_CHECK_EQUAL(z.getParam("summit"), 359);
  BOOST_CHECK(!z.getWarnings().empty());
  BOOST_CHECK(z.stateOK());
  BOOST_CHECK(z.setMinMaxUtil(0, 30));
  BOOST_CHECK(z.setSummitDelta(50));  // above maxutil-minutil: clipped, not fatal
  BOOST_CHECK_EQUAL(z.getParam("summitdelta"), 30);
  BOOST_CHECK(z.setMinMaxUtil(0, 100));
  BOOST_CHECK(z.setSummitDelta(40));
  BOOST_CHECK(z.setMinMaxUtil(0, 20));  // clips the existing summitdelta
  BOOST_CHECK_EQUAL(z.getParam("summitdelta"), 20);
  BOOST_CHECK(z.stateOK());

  int c = z.addComponent();
  BOOST_CHECK_EQUAL(c, 1);
  BOOST_CHECK_EQUAL(z.getComponentCount(), 2);
  BOOST_CHECK_EQUAL(z.getParam("summit", 1), 0);
  BOOST_CHECK_EQUAL(z.getParam("peakwidth", 1), 0);
  BOOST_CHECK_EQUAL(z.getParam("basewidth", 1), 0);
  BOOST_CHECK_EQUAL(z.getParam("summitdelta", 1), 50);
  BOOST_CHECK_EQUAL(z.getParam("minutil", 1), 0);
  BOOST_CHECK_EQUAL(z.getParam("maxutil", 1), 100);

  ZAIC_PEAK a(heading(), "course");
  BOOST_CHECK(!a.setSummitDelta(-1));
  BOOST_CHECK(!a.stateOK());
  BOOST_CHECK(a.extractIvPFunction() == nullptr);
  BOOST_CHECK(a.setSummitDelta(10));  // a later good call cannot undo the error
  BOOST_CHECK(!a.stateOK());

  ZAIC_PEAK b(heading(), "course");
  BOOST_CHECK(!b.setMinMaxUtil(50, 50));
  BOOST_CHECK(!b.stateOK());

  ZAIC_PEAK i(heading(), "course");
  BOOST_CHECK(!i.setSummit(10, 1));
  BOOST_CHECK(!i.stateOK());
  ZAIC_PEAK j(heading(), "course");
  BOOST_CHECK(!j.setPeakWidth(10, 3));
  ZAIC_PEAK k(heading(), "course");
  BOOST_CHECK(!k.setBaseWidth(-5));
  BOOST_CHECK(!k.stateOK());

  ZAIC_PEAK bad(heading(), "speed");
  BOOST_CHECK(!bad.stateOK());
  BOOST_CHECK(bad.extractIvPFunction() == nullptr);
  BOOST_CHECK(bad.getWarnings().find("speed") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(summit_insist_case_1) {
  for (bool insist : {true, false}) {
    ZAIC_PEAK z(heading(), "course");
    z.setSummit(90.25);
    z.setPeakWidth(0);
    z.setBaseWidth(0);
    z.setSummitInsist(insist);
    std::unique_ptr<IvPFunction> f(z.extractIvPFunction());
    BOOST_REQUIRE(f);
    if (insist) {
      BOOST_CHECK_EQUAL(f->size(), 3);
      BOOST_CHECK_EQUAL(at(f.get(), 90), 100);
      BOOST_CHECK_EQUAL(at(f.get(), 89), 0);
      BOOST_CHECK_EQUAL(at(f.get(), 91), 0);
    } else {
      BOOST_CHECK_EQUAL(f->size(), 1);
      BOOST_CHECK_EQUAL(at(f.get(), 90), 0);
    }
  }
}

BOOST_AUTO_TEST_CASE(summit_insist_case_2) {
  IvPDomain d;
  d.addDomain("speed", 0, 3.0, 31);
  for (bool insist : {true, false}) {
    ZAIC_PEAK z(d, "speed");
    z.setSummit(4.0);
    z.setPeakWidth(0.25);
    z.setBaseWidth(0.25);
    z.setSummitInsist(insist);
    std::unique_ptr<IvPFunction> f(z.extractIvPFunction());
    BOOST_REQUIRE(f);
    BOOST_CHECK_EQUAL(at(f.get(), 3.0), insist ? 100 : 0);
    BOOST_CHECK_EQUAL(at(f.get(), 2.9), 0);
    BOOST_CHECK_EQUAL(at(f.get(), 0), 0);
  }
}

BOOST_AUTO_TEST_CASE(value_wrap) {
  for (bool wrap : {true, false}) {
    ZAIC_PEAK z(heading(), "course");
    z.setParams(10, 20, 40, 30, 0, 100);
    z.setValueWrap(wrap);
    std::unique_ptr<IvPFunction> f(z.extractIvPFunction());
    BOOST_REQUIRE(f);
    if (wrap)
      BOOST_CHECK_CLOSE(at(f.get(), 350), at(f.get(), 30), 1e-9);  // both 20 degrees off
    else
      BOOST_CHECK_EQUAL(at(f.get(), 350), 0);
    BOOST_CHECK_CLOSE(at(f.get(), 30), 70, 1e-9);
  }
}

// The SimpleWaypoint behavior's two functions (Listing 13.6, Figure 46): six pieces over
// speed, three over a wrapped course.
BOOST_AUTO_TEST_CASE(simple_waypoint_functions) {
  IvPDomain d;
  d.addDomain("course", 0, 359, 360);
  d.addDomain("speed", 0, 4, 21);
  ZAIC_PEAK spd_zaic(d, "speed");
  spd_zaic.setSummit(2.0);
  spd_zaic.setPeakWidth(0.5);
  spd_zaic.setBaseWidth(1.0);
  spd_zaic.setSummitDelta(0.8);
  std::unique_ptr<IvPFunction> spd(spd_zaic.extractIvPFunction());
  BOOST_REQUIRE(spd);
  BOOST_CHECK_EQUAL(spd->size(), 6);
  BOOST_CHECK_EQUAL(spd->getDim(), 1);
  BOOST_CHECK_EQUAL(spd->getVarName(0), "speed");

  ZAIC_PEAK crs_zaic(d, "course");
  crs_zaic.setSummit(135);
  crs_zaic.setPeakWidth(0);
  crs_zaic.setBaseWidth(180.0);
  crs_zaic.setSummitDelta(0);
  crs_zaic.setValueWrap(true);
  std::unique_ptr<IvPFunction> crs(crs_zaic.extractIvPFunction());
  BOOST_REQUIRE(crs);
  BOOST_CHECK_EQUAL(crs->size(), 3);
  BOOST_CHECK_CLOSE(at(crs.get(), 135), 100, 1e-9);
  BOOST_CHECK_SMALL(at(crs.get(), 315), 1e-9);
  BOOST_CHECK_CLOSE(at(crs.get(), 0), 100 * (45.0 / 180), 1e-9);
}
