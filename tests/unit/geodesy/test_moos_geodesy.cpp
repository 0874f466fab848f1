#include <boost/test/unit_test.hpp>
#include <cmath>

#include "MOOSGeodesy.h"

namespace {
constexpr double kDegTol = 1e-8;  // essentials §6.6 suggested tolerances
constexpr double kMetreTol = 1e-3;

void checkToLatLon(const CMOOSGeodesy& g, double x, double y, double lat, double lon) {
  double rlat = 0, rlon = 0;
  BOOST_TEST_REQUIRE(g.UTM2LatLong(x, y, rlat, rlon));
  BOOST_CHECK_SMALL(rlat - lat, kDegTol);
  BOOST_CHECK_SMALL(rlon - lon, kDegTol);
  double n = 0, e = 0;  // and back
  BOOST_TEST_REQUIRE(g.LatLong2LocalUTM(rlat, rlon, n, e));
  BOOST_CHECK_SMALL(e - x, 1e-6);
  BOOST_CHECK_SMALL(n - y, 1e-6);
}
}  // namespace

BOOST_AUTO_TEST_CASE(forest_lake_datum) {
  CMOOSGeodesy g;
  BOOST_TEST_REQUIRE(g.Initialise(43.825300, -70.330400));
  BOOST_TEST(g.GetUTMZone() == "19T");
  BOOST_CHECK_SMALL(g.GetOriginEasting() - 393023.4815, kMetreTol);
  BOOST_CHECK_SMALL(g.GetOriginNorthing() - 4853329.6987, kMetreTol);
  checkToLatLon(g, 100, -200, 43.823514197, -70.329116743);
  checkToLatLon(g, 1000, 1000, 43.834445474, -70.318165016);
  checkToLatLon(g, -5000, 2500, 43.847062071, -70.393087641);
  checkToLatLon(g, 20000, -20000, 43.647878248, -70.078484552);
  checkToLatLon(g, 0, 0, 43.825300000, -70.330400000);
  double n = 0, e = 0;
  BOOST_TEST(g.LatLong2LocalUTM(43.83, -70.32, n, e));
  BOOST_CHECK_SMALL(e - 844.5925, kMetreTol);
  BOOST_CHECK_SMALL(n - 508.6127, kMetreTol);
}

BOOST_AUTO_TEST_CASE(mit_datum) {
  CMOOSGeodesy g;
  BOOST_TEST_REQUIRE(g.Initialise(42.358456, -71.087589));
  checkToLatLon(g, 200, -100, 42.357600170, -71.085132221);
  checkToLatLon(g, -1500, 800, 42.365322997, -71.106031950);
  double n = 0, e = 0;
  BOOST_TEST(g.LatLong2LocalUTM(42.36, -71.08, n, e));
  BOOST_CHECK_SMALL(e - 629.1975, kMetreTol);
  BOOST_CHECK_SMALL(n - 156.1279, kMetreTol);
}

BOOST_AUTO_TEST_CASE(southern_hemisphere) {
  CMOOSGeodesy g;
  BOOST_TEST_REQUIRE(g.Initialise(-33.8568, 151.2153));
  BOOST_TEST(g.GetUTMZone() == "56H");
  checkToLatLon(g, 500, 500, -33.852370741, 151.220796131);
}

BOOST_AUTO_TEST_CASE(continuous_across_zone_edge) {
  // Origin 100 m west of the 18/19 boundary at -72: walking east across the boundary must
  // give smoothly increasing x, not a jump of hundreds of kilometres.
  CMOOSGeodesy g;
  BOOST_TEST_REQUIRE(g.Initialise(42.0, -72.0012));
  BOOST_TEST(g.GetUTMZoneNumber() == 18);
  double prev_e = -1e9;
  for (int i = 0; i <= 20; ++i) {
    const double lon = -72.0012 + i * 0.0002;
    double n = 0, e = 0;
    BOOST_TEST_REQUIRE(g.LatLong2LocalUTM(42.0, lon, n, e));
    if (i > 0) BOOST_CHECK_SMALL(e - prev_e - 16.55, 0.1);  // ~16.55 m per 0.0002 deg here
    prev_e = e;
    double rlat = 0, rlon = 0;
    BOOST_TEST(g.UTM2LatLong(e, n, rlat, rlon));
    BOOST_CHECK_SMALL(rlon - lon, 1e-10);
    BOOST_CHECK_SMALL(rlat - 42.0, 1e-10);
  }
}

BOOST_AUTO_TEST_CASE(flat_local_grid) {
  CMOOSGeodesy g;
  BOOST_TEST_REQUIRE(g.Initialise(43.825300, -70.330400));
  double lat = 0, lon = 0;
  BOOST_TEST(g.LocalGrid2LatLong(100, -200, lat, lon));
  BOOST_CHECK_SMALL(lat - 43.823500469, kDegTol);
  BOOST_CHECK_SMALL(lon - -70.329152845, kDegTol);
  BOOST_TEST(g.LocalGrid2LatLong(1000, 1000, lat, lon));
  BOOST_CHECK_SMALL(lat - 43.834297656, kDegTol);
  BOOST_CHECK_SMALL(lon - -70.317928450, kDegTol);
  double n = 0, e = 0;
  BOOST_TEST(g.LatLong2LocalGrid(43.83, -70.32, n, e));
  BOOST_CHECK_SMALL(e - 833.8320, kMetreTol);
  BOOST_CHECK_SMALL(n - 522.3581, kMetreTol);
  // Beyond the approximation: NaN becomes (0,0) and false.
  BOOST_TEST(!g.LocalGrid2LatLong(1e8, 0, lat, lon));
  BOOST_TEST(lat == 0.0);
}

BOOST_AUTO_TEST_CASE(bad_datum_and_uninitialised) {
  CMOOSGeodesy g;
  double a = 0, b = 0;
  BOOST_TEST(!g.UTM2LatLong(1, 1, a, b));
  BOOST_TEST(!g.Initialise(NAN, 0));
  BOOST_TEST(!g.Initialise(85, 0));
  BOOST_TEST(!g.Initialise(0, 181));
  BOOST_TEST(!g.IsInitialised());
  BOOST_TEST(g.GetUTMZone() == "");
  BOOST_TEST(CMOOSGeodesy::DMS2DecDeg(4349.518) == 43.825300, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(utmZoneOf(60, 5) == 32);
  BOOST_TEST(utmZoneOf(78, 10) == 33);
  BOOST_TEST(utmBandOf(-33.8) == 'H');
}
