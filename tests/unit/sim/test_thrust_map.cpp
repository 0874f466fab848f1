#include <boost/test/unit_test.hpp>

#include "ThrustMap.h"

namespace tt = boost::test_tools;

namespace {
const char* kGuideMap = "-100:-3.5, -75:-3.2, -10:-2, 20:2.4, 50:4.2, 80:4.8, 100:5";
ThrustMap make(const std::string& s, bool reflect = false) {
  ThrustMap m;
  m.setReflect(reflect);
  BOOST_REQUIRE(m.setFromString(s));
  return m;
}
}  // namespace

BOOST_AUTO_TEST_CASE(default_map_is_linear_100_to_5) {
  ThrustMap m;
  BOOST_TEST(m.getSpeedValue(50) == 2.5);  // D2
  BOOST_TEST(m.getSpeedValue(100) == 5.0);
  BOOST_TEST(m.getSpeedValue(-50) == 0.0);  // no reflection by default
  BOOST_TEST(m.getMapString() == "-100:0,0:0,100:5");
}

BOOST_AUTO_TEST_CASE(guide_map_interpolates) {
  ThrustMap m = make(kGuideMap);
  BOOST_TEST(m.getSpeedValue(20) == 2.4);
  BOOST_TEST(m.getSpeedValue(35) == 3.3, tt::tolerance(1e-9));
  BOOST_TEST(m.getSpeedValue(10) == 1.2, tt::tolerance(1e-9));
  BOOST_TEST(m.getSpeedValue(-5) == -1.0, tt::tolerance(1e-9));
  BOOST_TEST(m.getSpeedValue(150) == 5.0);
}

BOOST_AUTO_TEST_CASE(guide_pruning_equivalents) {
  const std::string want = make(kGuideMap).getMapString();
  for (const char* s :
       {"-120:-5, -100:-3.5, -75:-3.2, -10:-2, 20:2.4, 50:4.2, 80:4.8, 100:5.0, 120:6",
        "-100:-3.5, -75:-3.2, -10:-2, 20:2.4, 50:4.2, 80:4.8, 90:4, 100:5.0",
        "-100:-3.5, -75:-3.2, -10:-2, 0:0, 20:2.4, 50:4.2, 80:4.8, 100:5.0",
        "-100:-3.5, -75:-3.2, -10:-2, 0:1, 20:2.4, 50:4.2, 80:4.8, 100:5.0"})
    BOOST_TEST(make(s).getMapString() == want, s);
  unsigned int pruned = 0;
  ThrustMap m;
  BOOST_TEST(m.setFromString("-120:-5, 20:2.4, 90:4, 100:3, 0:1", &pruned));
  BOOST_TEST(pruned == 3u);  // -120:-5 out of domain, 100:3 below 90:4, 0:1 at zero thrust
  BOOST_TEST(m.setFromString("0:0, 20:1", &pruned));
  BOOST_TEST(pruned == 0u);
}

BOOST_AUTO_TEST_CASE(guide_implied_end_points) {
  BOOST_TEST(make("-75:-3.2, -10:-2, 20:2.4, 50:4.2, 80:4.8").getMapString() ==
             make("-100:-3.2, -75:-3.2, -10:-2, 20:2.4, 50:4.2, 80:4.8, 100:4.8").getMapString());
}

BOOST_AUTO_TEST_CASE(guide_reflection) {
  const std::string explicit_map =
      make("-100:-5, -80:-4.8, -50:-4.2, -20:-2.4, 20:2.4, 50:4.2, 80:4.8, 100:5").getMapString();
  BOOST_TEST(make("20:2.4, 50:4.2, 80:4.8, 100:5", true).getMapString() == explicit_map);
  // Negative pairs given: reflect is ignored.
  BOOST_TEST(make("-50:-1, 100:5", true).getSpeedValue(-100) == -1.0);
}

BOOST_AUTO_TEST_CASE(guide_inverse_lowest_magnitude) {
  ThrustMap m = make("-75:-3.2, -10:-2, 20:2.4, 50:4.2, 80:4.8");
  BOOST_TEST(m.getThrustValue(4.8) == 80.0);
  BOOST_TEST(m.getThrustValue(5) == 80.0);
  BOOST_TEST(m.getThrustValue(-3.2) == -75.0);
  BOOST_TEST(m.getThrustValue(3.3) == 35.0, tt::tolerance(1e-9));
  BOOST_TEST(m.getThrustValue(0) == 0.0);
  BOOST_TEST(ThrustMap().getThrustValue(-1) == 0.0);
}

BOOST_AUTO_TEST_CASE(alpha_and_example_maps) {
  BOOST_TEST(make("0:0, 20:1, 40:2, 60:3, 80:4, 100:5").getSpeedValue(50) == 2.5);
  ThrustMap ex = make("0:0, 20:1, 40:2, 60:3, 80:5, 100:5");
  BOOST_TEST(ex.getThrustValue(5) == 80.0);
}

BOOST_AUTO_TEST_CASE(bad_strings_leave_map_unchanged) {
  ThrustMap m = make(kGuideMap);
  const std::string before = m.getMapString();
  BOOST_TEST(!m.setFromString("20:x"));
  BOOST_TEST(!m.setFromString("20"));
  BOOST_TEST(m.getMapString() == before);
}
