#include <boost/test/unit_test.hpp>

#include "NodeReporter.h"

namespace tt = boost::test_tools;

namespace {
NodeReporter alphaReporter() {
  NodeReporterConfig c;
  c.name = "alpha";
  c.platform_type = "kayak";
  c.platform_color = "yellow";
  c.platform_length = 4;
  return NodeReporter(c);
}
void feedNav(NodeReporter& r, double t, double x = 10, double y = -20, double hdg = 90,
             double spd = 2) {
  r.onNav("X", x, t);
  r.onNav("Y", y, t);
  r.onNav("HEADING", hdg, t);
  r.onNav("SPEED", spd, t);
  r.onNav("DEPTH", 0, t);
}
}  // namespace

BOOST_AUTO_TEST_CASE(alpha_report_fields) {
  NodeReporter r = alphaReporter();
  BOOST_TEST(!r.makeReport(0));  // nothing before navigation
  feedNav(r, 1);
  r.onHelmState("DRIVE", 1);
  auto rep = r.makeReport(1.5);
  BOOST_REQUIRE(rep);
  BOOST_TEST(rep->getSpec() ==
             "NAME=alpha,X=10,Y=-20,SPD=2,HDG=90,DEP=0,TYPE=kayak,COLOR=yellow,MODE=DRIVE,INDEX=0,"
             "TIME=1.5,LENGTH=4");
  BOOST_TEST(*r.makeReport(2)->index == 1u);
}

BOOST_AUTO_TEST_CASE(helm_modes) {
  NodeReporter r = alphaReporter();
  BOOST_TEST(r.helmMode(0) == "NOHELM-EVER");
  r.onHelmState("PARK", 10);
  BOOST_TEST(r.helmMode(11) == "DISENGAGED");
  r.onHelmState("DRIVE", 12);
  BOOST_TEST(r.helmMode(12) == "DRIVE");
  r.onHelmSummary(
      "iter=72,ofnum=1,warnings=0,time=127349406.22,solve_time=0.00,create_time=0.00,"
      "loop_time=0.00,var=course:209.0,var=speed:1.2,halted=false,running_bhvs=none,"
      "modes=MODE@ACTIVE:LOITERING,active_bhvs=loiter$17.8$100.00$9$0.04$0/0");
  BOOST_TEST(r.helmMode(13) == "MODE@ACTIVE:LOITERING");
  BOOST_TEST(r.helmMode(17) == "MODE@ACTIVE:LOITERING");  // 5 s is the threshold
  BOOST_TEST(r.helmMode(20.4) == "NOHELM-8");
  // A helm without modes (Alpha) reports modes=none: the node report says DRIVE.
  r.onHelmState("DRIVE", 21);
  r.onHelmSummary("iter=80,modes=none,halted=false");
  BOOST_TEST(r.helmMode(21) == "DRIVE");
}

BOOST_AUTO_TEST_CASE(default_lengths_by_type) {
  NodeReporterConfig c;
  c.name = "x";
  c.platform_type = "ship";
  NodeReporter r(c);
  feedNav(r, 0);
  BOOST_TEST(*r.makeReport(0)->length == 18.0);
  BOOST_TEST(defaultPlatformLength("GLIDER") == 3.0);
  BOOST_TEST(defaultPlatformLength("submarine") == 0.0);
}

BOOST_AUTO_TEST_CASE(static_and_dynamic_riders) {
  NodeReporter r = alphaReporter();
  BOOST_TEST(r.addAspect("ID=439"));
  BOOST_TEST(r.addAspect("FUEL_TYPE=gas"));
  BOOST_TEST(r.addAspect("FUEL_TYPE=diesel"));  // same key: replaces, no warning
  BOOST_TEST(!r.addAspect("=3"));
  std::string why;
  BOOST_TEST(r.addRider("var=ENGINE_TEMP, rfid=ETMP, policy=always, prec=2", why));
  BOOST_TEST(r.addRider("var=FUEL_LEVEL, rfid=FUEL, policy=updated+15, prec=1", why));
  BOOST_TEST(!r.addRider("var=X", why));
  BOOST_TEST(!r.addRider("var=X, rfid=Y, policy=sometimes", why));
  feedNav(r, 0);
  r.onRiderMail("ENGINE_TEMP", 145.3217);
  r.onRiderMail("FUEL_LEVEL", 84.54);
  std::string s = r.makeReport(0)->getSpec();
  BOOST_TEST(s.find("LENGTH=4,ID=439,FUEL_TYPE=diesel,ETMP=145.32,FUEL=84.5") != std::string::npos);
  // FUEL unchanged: left out until 15 s passed or it changes.
  s = r.makeReport(1)->getSpec();
  BOOST_TEST(s.find("ETMP=145.32") != std::string::npos);
  BOOST_TEST(s.find("FUEL=") == std::string::npos);
  r.onRiderMail("FUEL_LEVEL", 84.4);
  BOOST_TEST(r.makeReport(2)->getSpec().find("FUEL=84.4") != std::string::npos);
  BOOST_TEST(r.makeReport(3)->getSpec().find("FUEL=") == std::string::npos);
  BOOST_TEST(r.makeReport(17.5)->getSpec().find("FUEL=84.4") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(blackout_interval) {
  NodeReporter r = alphaReporter();
  r.config().blackout_interval = 2;
  feedNav(r, 0);
  BOOST_TEST(r.makeReport(0).has_value());
  BOOST_TEST(!r.makeReport(1.0));
  BOOST_TEST(!r.makeReport(1.9));
  BOOST_TEST(r.makeReport(2.0).has_value());
  r.config().blackout_variance = 1;
  r.makeReport(10);
  BOOST_TEST(!r.makeReport(10.9));             // at least 2 - 1
  BOOST_TEST(r.makeReport(13.1).has_value());  // at most 2 + 1
}

BOOST_AUTO_TEST_CASE(extrapolation_thresholds) {
  NodeReporter r = alphaReporter();
  r.config().extrap_enabled = true;
  feedNav(r, 0, 0, 0, 90, 2);
  BOOST_TEST(r.makeReport(0).has_value());
  // On the extrapolated track: held back.
  feedNav(r, 1, 2, 0, 90, 2);
  BOOST_TEST(!r.makeReport(1));
  // 0.3 m off track: posted.
  feedNav(r, 2, 4, 0.3, 90, 2);
  BOOST_TEST(r.makeReport(2).has_value());
  // Heading change above 1 degree: posted.
  feedNav(r, 2.5, 5, 0.3, 91.5, 2);
  BOOST_TEST(r.makeReport(2.5).has_value());
  // Max gap.
  r.config().extrap_max_gap = 5;
  feedNav(r, 3, 5, 0.3, 91.5, 0);
  BOOST_TEST(r.makeReport(3).has_value());
  BOOST_TEST(!r.makeReport(7));
  BOOST_TEST(r.makeReport(8.5).has_value());
}

BOOST_AUTO_TEST_CASE(crossfill_policies) {
  CMOOSGeodesy geo;
  BOOST_REQUIRE(geo.Initialise(43.825300, -70.330400));
  NodeReporter r = alphaReporter();
  r.setGeodesy(geo);
  r.onNav("SPEED", 1, 0);
  r.onNav("LAT", 43.83, 0);
  r.onNav("LONG", -70.32, 0);
  BOOST_TEST(!r.makeReport(0)->x);  // literal: only what was received
  BOOST_REQUIRE(parseCrossFillPolicy("fill-empty"));
  r.config().crossfill = *parseCrossFillPolicy("fill-empty");
  auto rep = r.makeReport(1);
  BOOST_TEST(*rep->x == 844.5925, tt::tolerance(1e-5));
  BOOST_TEST(*rep->y == 508.6127, tt::tolerance(1e-5));
  r.onNav("X", 0, 2);
  r.onNav("Y", 0, 2);
  r.config().crossfill = *parseCrossFillPolicy("use-latest");
  rep = r.makeReport(2);
  BOOST_TEST(*rep->lat == 43.8253, tt::tolerance(1e-9));  // x/y newer: lat/lon follow them
  r.config().crossfill = CrossFillPolicy::Global;
  rep = r.makeReport(3);
  BOOST_TEST(*rep->x == 844.5925, tt::tolerance(1e-5));
  r.config().coord_policy_global = true;
  rep = r.makeReport(4);
  BOOST_TEST(!rep->x);
  BOOST_TEST(rep->lat.has_value());
  BOOST_TEST(!parseCrossFillPolicy("sometimes"));
}
