#include <boost/test/unit_test.hpp>
#include <cmath>

#include "GeomUtils.h"
#include "XYFormatUtils.h"

namespace tt = boost::test_tools;

BOOST_AUTO_TEST_CASE(guide_standard_form_round_trips) {
  const std::string spec = "pts={60,-40:60,-160:150,-160:180,-100:150,-40},label=foxtrot,type=top";
  XYSegList s = string_to_seglist(spec);
  BOOST_TEST(s.size() == 5u);
  BOOST_TEST(s.get_vx(3) == 180.0);
  BOOST_TEST(s.get_vy(3) == -100.0);
  BOOST_TEST(s.get_label() == "foxtrot");
  BOOST_TEST(s.get_type() == "top");
  BOOST_TEST(s.get_spec() == spec);
}

BOOST_AUTO_TEST_CASE(guide_z_form_round_trips) {
  const std::string spec = "pts={60,-40,2:60,-160,2:150,-160,2:180,-100,2:150,-40,2},label=foxtrot";
  XYSegList s = string_to_seglist(spec);
  BOOST_TEST(s.size() == 5u);
  BOOST_TEST(s.get_vz(4) == 2.0);
  BOOST_TEST(s.get_spec() == spec);
}

BOOST_AUTO_TEST_CASE(guide_all_optional_fields) {
  // The guide writes the braces around "pts=..." in this example.
  XYSegList s = string_to_seglist(
      "{pts=60,-40,2:60,-160,2:150,-160,2:180,-100,2:150,-40,2},label=foxtrot,"
      "label_color=green, source=henry, type=return_path, time=30, active=false,"
      "vertex_color=white, vertex_size=5, edge_size=2, edge_color=red, msg=bingo");
  BOOST_TEST(s.size() == 5u);
  BOOST_TEST(s.get_label_color() == "green");
  BOOST_TEST(s.get_type() == "return_path");
  BOOST_TEST(!s.active());
  BOOST_TEST(s.get_edge_size() == 2.0);
  BOOST_TEST(s.get_edge_color() == "red");
  BOOST_TEST(s.get_msg() == "bingo");
  BOOST_TEST(string_to_seglist(s.get_spec()).get_spec() == s.get_spec());
}

BOOST_AUTO_TEST_CASE(waypoint_forms_of_guide_23) {
  XYSegList a = string_to_seglist("60,-40:60,-160:150,-160:180,-100:150,-40");
  BOOST_TEST(a.size() == 5u);
  XYSegList b = string_to_seglist("0,0");
  BOOST_TEST(b.size() == 1u);
}

BOOST_AUTO_TEST_CASE(lawnmower_unrotated) {
  XYSegList s = string_to_seglist(
      "format=lawnmower, x=0, y=40, height=60, width=180, lane_width=15, rows=north-south, "
      "startx=20, starty=-300");
  // Lanes every 15 m across 180 m: 13 lanes of two vertices; the corner nearest the start.
  BOOST_TEST(s.size() == 26u);
  BOOST_TEST(s.get_vx(0) == 90.0);
  BOOST_TEST(s.get_vy(0) == 10.0);
  BOOST_TEST(s.get_vx(1) == 90.0);
  BOOST_TEST(s.get_vy(1) == 70.0);
  BOOST_TEST(s.get_vx(2) == 75.0);
  BOOST_TEST(s.get_vy(2) == 70.0);
  BOOST_TEST(s.get_vx(25) == -90.0);
}

// The Delta mission's survey (s4_delta/delta.bhv), as the original lays it out (its
// reference log's VIEW_SEGLIST): pts={70,-90:55,-90:50,-80:55,-70:70,-70:90,-90:105,-90:
// 110,-80:105,-70:90,-70}.
BOOST_AUTO_TEST_CASE(delta_bowtie) {
  XYSegList s = string_to_seglist(
      "format=bowtie, label=dudley_bowtie, x=80, y=-80, wid1=10, wid2=25, wid3=30, height=20");
  BOOST_REQUIRE(s.size() == 10u);
  BOOST_TEST(s.get_label() == "dudley_bowtie");
  const double expected[10][2] = {{70, -90}, {55, -90},  {50, -80},  {55, -70},  {70, -70},
                                  {90, -90}, {105, -90}, {110, -80}, {105, -70}, {90, -70}};
  for (unsigned int i = 0; i < 10; ++i) {
    BOOST_TEST(s.get_vx(i) == expected[i][0]);
    BOOST_TEST(s.get_vy(i) == expected[i][1]);
  }
  // Missing height, a bad width, or no width at all: refused.
  BOOST_TEST(string_to_seglist("format=bowtie, x=0, y=0, wid1=10").size() == 0u);
  BOOST_TEST(string_to_seglist("format=bowtie, x=0, y=0, wid1=-1, height=5").size() == 0u);
  BOOST_TEST(string_to_seglist("format=bowtie, x=0, y=0, height=5").size() == 0u);
}

BOOST_AUTO_TEST_CASE(guide_lawnmower_rotated_and_rads_equivalent) {
  XYSegList s = string_to_seglist(
      "format=lawnmower, label=foxtrot, x=0, y=40, height=60, width=180, lane_width=15, "
      "rows=north-south, startx=20, starty=-300, degs=45");
  BOOST_TEST(s.size() == 26u);
  BOOST_TEST(s.get_label() == "foxtrot");
  // Every vertex stays within the rotated 180x60 box's circumscribed circle.
  for (unsigned int i = 0; i < s.size(); ++i)
    BOOST_TEST(distPointToPoint(0, 40, s.get_vx(i), s.get_vy(i)) <= std::hypot(90, 30) + 1e-9);
  // The first vertex is the corner nearest (20,-300).
  const double d0 = distPointToPoint(20, -300, s.get_vx(0), s.get_vy(0));
  for (unsigned int i = 0; i < s.size(); ++i)
    BOOST_TEST(d0 <= distPointToPoint(20, -300, s.get_vx(i), s.get_vy(i)) + 1e-9);
  XYSegList r = string_to_seglist(
      "format=lawnmower, label=foxtrot, x=0, y=40, height=60, width=180, lane_width=15, "
      "rows=north-south, startx=20, starty=-300, rads=0.785398, degs=10");
  BOOST_TEST(r.size() == s.size());
  for (unsigned int i = 0; i < s.size(); ++i) {
    BOOST_CHECK_SMALL(r.get_vx(i) - s.get_vx(i), 1e-3);
    BOOST_CHECK_SMALL(r.get_vy(i) - s.get_vy(i), 1e-3);
  }
}

BOOST_AUTO_TEST_CASE(delta_mission_lawnmower_with_vname) {
  XYSegList s = string_to_seglist(
      "vname=henry, x=10, y=-20, format=lawnmower, label=delta, width=70, height=30, "
      "lane_width=8, rows=north-south, degs=80");
  BOOST_TEST(s.size() > 0u);
  BOOST_TEST(s.get_label() == "delta");
  XYSegList ew = string_to_seglist(
      "format=lawnmower, x=0, y=0, width=100, height=20, lane_width=10, rows=east-west");
  BOOST_TEST(ew.size() == 6u);  // lanes at y=-10,0,10
  BOOST_TEST(ew.get_vy(0) == -10.0);
  BOOST_TEST(ew.get_vy(1) == -10.0);
}

BOOST_AUTO_TEST_CASE(operations) {
  XYSegList s;
  s.add_vertex(0, 0);
  s.add_vertex(10, 0);
  s.add_vertex(10, 10);
  BOOST_TEST(s.length() == 20.0);
  BOOST_TEST(s.dist_to_point(5, 3) == 3.0);
  BOOST_TEST(s.closest_vertex(9, 9) == 2u);
  BOOST_TEST(s.closest_segment(9, 9) == 1u);
  BOOST_TEST(s.segs_cross(5, -5, 5, 5));
  s.rotate(90, 0, 0);
  BOOST_TEST(s.get_vx(1) == 0.0, tt::tolerance(1e-9));
  BOOST_TEST(s.get_vy(1) == -10.0, tt::tolerance(1e-9));
  s.reverse();
  BOOST_TEST(s.get_vx(2) == 0.0);
  BOOST_TEST(!s.alter_vertex(7, 1, 1));
  BOOST_TEST(s.delete_vertex(0));
  BOOST_TEST(s.size() == 2u);
}

BOOST_AUTO_TEST_CASE(bad_input_is_empty) {
  for (const char* s : {"", "pts={}", "pts={1}", "pts={a,b}", "label=x", "format=zigzag",
                        "format=lawnmower, x=0, y=0, width=0, height=10, lane_width=1",
                        "format=lawnmower, width=10, height=10, lane_width=-1",
                        "format=lawnmower, width=10, height=10, lane_width=1, rows=diagonal",
                        "pts={1,2:3,4},bogus=1", "1,2:3", "}{"})
    BOOST_TEST(string_to_seglist(s).size() == 0u, s);
}
