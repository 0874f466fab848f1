#include <boost/test/unit_test.hpp>
#include <cmath>

#include "GeomUtils.h"
#include "XYFormatUtils.h"

namespace tt = boost::test_tools;

BOOST_AUTO_TEST_CASE(guide_standard_forms_round_trip) {
  const std::string spec = "pts={60,-40:60,-160:150,-160:150,-40},label=foxtrot,type=one";
  XYPolygon p = string_to_poly(spec);
  BOOST_TEST(p.size() == 4u);
  BOOST_TEST(p.is_convex());
  BOOST_TEST(p.get_spec() == spec);
  const std::string zspec = "pts={60,-40,4:60,-160,4:150,-160,4:150,-40,4},label=foxtrot,type=one";
  XYPolygon z = string_to_poly(zspec);
  BOOST_TEST(z.get_vz(2) == 4.0);
  BOOST_TEST(z.get_spec() == zspec);
}

BOOST_AUTO_TEST_CASE(guide_legacy_and_pairs_forms_agree) {
  XYPolygon a = string_to_poly("60,-40:60,-160:150,-160:180,-100:150,-40:label,foxtrot");
  XYPolygon b = string_to_poly("label=foxtrot, pts={60,-40:60,-160:150,-160:180,-100:150,-40}");
  BOOST_TEST(a.size() == 5u);
  BOOST_TEST(a.get_label() == "foxtrot");
  BOOST_TEST(a.get_spec() == b.get_spec());
}

BOOST_AUTO_TEST_CASE(guide_radial) {
  XYPolygon p = string_to_poly("format=radial, label=foxtrot, x=0, y=40, radius=60, pts=6, snap=1");
  BOOST_TEST(p.size() == 6u);
  BOOST_TEST(p.is_convex());
  BOOST_TEST(p.is_clockwise());
  BOOST_TEST(p.get_label() == "foxtrot");
  // Clockwise from bearing 30 (half a step east of north), snapped to whole metres, as
  // the original lays radial polygons out (Charlie's and Delta's reference logs).
  BOOST_TEST(p.get_spec() == "pts={30,92:60,40:30,-12:-30,-12:-60,40:-30,92},label=foxtrot");
  // Delta's 8 points around (20,-80), radius 20: the original's VIEW_POLYGON.
  BOOST_TEST(string_to_poly("radial:: x=20, y=-80, radius=20, pts=8, snap=1").get_spec() ==
             "pts={28,-62:38,-72:38,-88:28,-98:12,-98:2,-88:2,-72:12,-62}");
}

BOOST_AUTO_TEST_CASE(guide_ellipse_and_rads_equivalent) {
  XYPolygon p = string_to_poly(
      "label=golf, format=ellipse, x=0, y=40, degs=45, pts=14, snap=1, major=100, minor=70");
  BOOST_TEST(p.size() == 14u);
  BOOST_TEST(p.is_convex());
  BOOST_TEST(p.get_label() == "golf");
  // The first vertex is the end of the major axis, rotated 45 degrees clockwise from east.
  BOOST_TEST(p.get_vx(0) == std::round(50 * std::cos(M_PI / 4)));
  BOOST_TEST(p.get_vy(0) == std::round(40 - 50 * std::sin(M_PI / 4)));
  XYPolygon r = string_to_poly(
      "label=golf, format=ellipse, x=0, y=40, rads=0.785398, pts=14, snap=1, major=100, minor=70");
  BOOST_TEST(r.get_spec() == p.get_spec());
  BOOST_TEST(string_to_poly("format=ellipse, x=0, y=0, major=10, minor=5, pts=3").size() == 0u);
}

BOOST_AUTO_TEST_CASE(guide_optional_fields_two_equivalent_forms) {
  XYPolygon a = string_to_poly(
      "format=radial, x=60, y=-40, radius=60, pts=8, snap=1, label=home, label_color=red, "
      "source=henry, type=survey, time=30, active=true, vertex_color=white, vertex_size=5, "
      "edge_size=2");
  XYPolygon b = string_to_poly(
      "format,radial:60,-40:radius,60:pts,8:snap,1:label,home:label_color,red:source,henry:"
      "type,survey:time,30:active,true:vertex_color,white:vertex_size,5:edge_size,2");
  BOOST_TEST(a.size() == 8u);
  BOOST_TEST(a.get_source() == "henry");
  BOOST_TEST(a.get_edge_size() == 2.0);
  BOOST_TEST(a.get_spec() == b.get_spec());
}

BOOST_AUTO_TEST_CASE(mission_polygons) {
  // From the Charlie/Delta/Loiter chapters and the wormhole example.
  BOOST_TEST(string_to_poly("format=radial, x=0, y=-75, radius=40, pts=6, snap=1").size() == 6u);
  BOOST_TEST(string_to_poly("format=ellipse, x=110, y=-75, degs=150, pts=14, major=80, minor=20")
                 .is_convex());
  BOOST_TEST(string_to_poly("format=ellipse,x=80,y=-180,degs=0,major=160,minor=20,pts=20")
                 .contains(80, -180));
  // The waypoint behavior falls back to a polygon for these "points" values.
  BOOST_TEST(string_to_seglist("format=radial, x=0, y=40, radius=60, pts=6").size() == 0u);
}

BOOST_AUTO_TEST_CASE(non_convex_rejected_by_default_accepted_general) {
  const std::string notch = "pts={0,0:10,0:10,10:5,5:0,10}";
  BOOST_TEST(string_to_poly(notch).size() == 0u);
  XYPolygon g = string_to_poly_general(notch);
  BOOST_TEST(g.size() == 5u);
  BOOST_TEST(!g.is_convex());
  BOOST_TEST(g.is_simple());
  BOOST_TEST(g.contains(2, 2));
  BOOST_TEST(!g.contains(5, 8));  // inside the notch
  BOOST_TEST(g.area() == 75.0, tt::tolerance(1e-9));
  // A bow tie crosses itself: neither form takes it; nor a pentagram.
  BOOST_TEST(string_to_poly_general("pts={0,0:10,10:10,0:0,10}").size() == 0u);
  BOOST_TEST(string_to_poly("pts={0,10:6,-8:-10,3:10,3:-6,-8}").size() == 0u);
}

BOOST_AUTO_TEST_CASE(queries) {
  XYPolygon sq = string_to_poly("pts={0,0:10,0:10,10:0,10}");
  BOOST_TEST(sq.contains(5, 5));
  BOOST_TEST(sq.contains(10, 5));  // boundary counts
  BOOST_TEST(!sq.contains(11, 5));
  BOOST_TEST(sq.dist_to_poly(5, 5) == 0.0);
  BOOST_TEST(sq.dist_to_poly(13, 14) == 5.0, tt::tolerance(1e-9));
  BOOST_TEST(sq.dist_to_poly(5, -5, 0) == 5.0, tt::tolerance(1e-9));
  BOOST_TEST(sq.dist_to_poly(5, -5, 180) == -1.0);
  BOOST_TEST(sq.seg_intercepts(-5, 5, 15, 5));
  BOOST_TEST(sq.seg_intercepts(2, 2, 3, 3));
  BOOST_TEST(!sq.seg_intercepts(-5, -5, -1, 20));
  BOOST_TEST(sq.perimeter() == 40.0);
  BOOST_TEST(sq.get_centroid_x() == 5.0, tt::tolerance(1e-9));
  double rx = 0, ry = 0;
  sq.closest_point_on_poly(5, 20, rx, ry);
  BOOST_TEST(rx == 5.0);
  BOOST_TEST(ry == 10.0);
  XYPolygon inner = string_to_poly("pts={2,2:4,2:4,4}");
  XYPolygon far = string_to_poly("pts={20,20:30,20:30,30}");
  XYPolygon overlap = string_to_poly("pts={5,5:15,5:15,15:5,15}");
  BOOST_TEST(sq.contains(inner));
  BOOST_TEST(sq.intersects(inner));
  BOOST_TEST(!sq.intersects(far));
  BOOST_TEST(sq.intersects(overlap));
}

BOOST_AUTO_TEST_CASE(bad_input_is_empty) {
  for (const char* s : {"", "pts={0,0:1,1}", "pts={0,0:1,1:2,2}", "format=radial, x=0, y=0, pts=6",
                        "format=radial, x=0, y=0, radius=10, pts=2", "format=square, x=0, y=0",
                        "format=radial, radius=10, pts=6", "pts={a:b:c}", "label,foo",
                        "format=radial, x=0, y=0, radius=10, pts=6, bogus=1"})
    BOOST_TEST(string_to_poly(s).size() == 0u, s);
}
