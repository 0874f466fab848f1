// Buffer polygons (the AvoidObstacle behavior's drawings), polygon distance, octagons, and
// the VIEW_POLYGON text they are drawn with.
#include <boost/test/unit_test.hpp>

#include "ObstacleGeometry.h"
#include "PolygonView.h"
#include "XYFormatUtils.h"

namespace tt = boost::test_tools;

BOOST_AUTO_TEST_CASE(buffer_matches_the_originals_mid_poly) {
  // ob_3 of Bo-Alpha, pushed out by 3 m: the original drew ob_3_mid_poly as
  // pts={59,-98:60.87409,-98.65739:65.87409,-102.65739:67,-105:67,-112:...:53,-98}.
  const XYPolygon ob3 =
      string_to_poly("pts={59,-101:64,-105:64,-112:59,-116:53,-116:48,-112:48,-105:53,-101}");
  const XYPolygon mid = bufferedPolygon(ob3, 3);
  BOOST_REQUIRE(mid.size() == 16u);
  const double expect[][2] = {{59, -98},  {60.87409, -98.65739}, {65.87409, -102.65739}, {67, -105},
                              {67, -112}, {65.87409, -114.34261}};
  for (unsigned int i = 0; i < 6; ++i) {
    BOOST_TEST(mid.get_vx(i) == expect[i][0], tt::tolerance(1e-5));
    BOOST_TEST(mid.get_vy(i) == expect[i][1], tt::tolerance(1e-5));
  }
  BOOST_TEST(mid.get_vx(15) == 53);
  BOOST_TEST(mid.get_vy(15) == -98);
  BOOST_TEST(mid.contains(ob3));
  // Counter-clockwise input grows outward too.
  XYPolygon ccw = ob3;
  ccw.reverse();
  BOOST_TEST(bufferedPolygon(ccw, 3).contains(ob3));
  BOOST_TEST(bufferedPolygon(ob3, 0).size() == 8u);
}

BOOST_AUTO_TEST_CASE(polygon_distance) {
  const XYPolygon a = string_to_poly("pts={0,0:10,0:10,10:0,10}");
  const XYPolygon b = string_to_poly("pts={20,0:30,0:30,10:20,10}");
  const XYPolygon c = string_to_poly("pts={5,5:15,5:15,15:5,15}");
  BOOST_TEST(polygonDistance(a, b) == 10);
  BOOST_TEST(polygonDistance(a, c) == 0);
  const XYPolygon d = string_to_poly("pts={13,13:16,13:16,16:13,16}");
  BOOST_TEST(polygonDistance(a, d) == std::sqrt(18.0), tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(octagon_has_the_original_files_shape) {
  // ob_0 of the Bo-Alpha file: 107,-101:112,-106:112,-113:107,-118:100,-118:95,-113:...,
  // an octagon of radius ~9.2 around (103.5,-109.5) rounded to metres.
  const XYPolygon o = octagon(103.5, -109.5, 9.2, 1);
  const double expect[][2] = {{107, -101}, {112, -106}, {112, -113}, {107, -118},
                              {100, -118}, {95, -113},  {95, -106},  {100, -101}};
  BOOST_REQUIRE(o.size() == 8u);
  for (unsigned int i = 0; i < 8; ++i) {
    BOOST_TEST(o.get_vx(i) == expect[i][0]);
    BOOST_TEST(o.get_vy(i) == expect[i][1]);
  }
}

BOOST_AUTO_TEST_CASE(view_spec_in_the_originals_field_order) {
  PolygonStyle s;
  BOOST_TEST(s.set("fill_color", "gray60"));
  BOOST_TEST(s.set("vertex_size", "0"));
  BOOST_TEST(s.set("label_color", "white"));
  BOOST_TEST(!s.set("vertex_size", "big"));
  BOOST_TEST(!s.set("wibble", "1"));
  const XYPolygon p = string_to_poly("pts={0,0:3,0:0,3}");
  BOOST_TEST(polygonViewSpec(p, "ob", s) ==
             "pts={0,0:3,0:0,3},label=ob,label_color=white,fill_color=gray60,vertex_size=0");
  BOOST_TEST(erasedPolygonSpec("ob") == "pts={0,0:9,0:0,9},active=false,label=ob");
}
