// Each VIEW_* string of the original's logs and the guide into a shape, and the label,
// active=false and duration rules of users guide 46.8.
#include <boost/test/unit_test.hpp>

#include "GeoShapes.h"

namespace {

struct Fixture {
  ChangeLog log;
  GeoShapes shapes{log};
  GeoShapes::Outcome post(const std::string& var, const std::string& spec, double now = 0) {
    return shapes.post(*kindOfVariable(var), spec, now);
  }
};

}  // namespace

BOOST_FIXTURE_TEST_CASE(every_view_variable_of_the_logs_and_guide_parses, Fixture) {
  using O = GeoShapes::Outcome;
  BOOST_TEST((post("VIEW_POINT",
                   "x=60,y=-120,active=true,label=alpha's nextpt,label_color=green,"
                   "vertex_color=red,vertex_size=5") == O::Added));
  BOOST_TEST((post("VIEW_SEGLIST",
                   "pts={60,-40:60,-120:150,-120:180,-80:150,-40},label=alpha_"
                   "waypt_survey,label_color=white,edge_color=white,vertex_color="
                   "yellow,vertex_size=2,edge_size=1") == O::Added));
  BOOST_TEST((post("VIEW_POLYGON",
                   "pts={117,-32:107,-42:107,-58:117,-68:133,-68:143,-58:143,-42:"
                   "133,-32},label=ben_loiter,edge_color=orange") == O::Added));
  BOOST_TEST((post("VIEW_POLYGON", "edge_size,0.0:vertex_size,0.0:0,-50:0,-150:150,-150:150,-50") ==
              O::Added));
  BOOST_TEST((post("VIEW_CIRCLE",
                   "x=0,y=0,radius=85,label=alert_abe,edge_color=gray70,time="
                   "17979067207.71,duration=3,vertex_size=0,edge_size=1") == O::Added));
  BOOST_TEST((post("VIEW_SEGLR",
                   "pts={-10.0,-30.7:-10.0,-31.2},ray=186.0,label=abe_seglr,"
                   "vertex_color=lime_green,vertex_size=2,ray_len=20,head_size=1") == O::Added));
  BOOST_TEST((post("VIEW_VECTOR", "x=5,y=10,ang=45,mag=20,label=pingu,head_size=12") == O::Added));
  BOOST_TEST((post("VIEW_MARKER",
                   "type=efield,x=100,y=20,scale=4.3,label=alpha,color=red,"
                   "width=4.5") == O::Added));
  BOOST_TEST((post("VIEW_RANGE_PULSE",
                   "x=99.2,y=68.9,radius=50,duration=6,fill=0.9,label=archie_"
                   "ping,edge_color=white,fill_color=white,time=2700438154.35,"
                   "edge_size=1") == O::Added));
  BOOST_TEST((post("VIEW_COMMS_PULSE",
                   "sx=91,sy=29,tx=6.7,ty=1.4,beam_width=7,duration=10,fill="
                   "0.35,label=GILDA2HENRY_MSG,fill_color=white,time="
                   "1350201497.27") == O::Added));
  BOOST_TEST((post("VIEW_GRID",
                   "pts={-50,-40:-10,0:180,0:180,-150:-50,-150},cell_size=5,"
                   "cell_vars=x:0:y:0,cell_min=x:0,cell_max=x:10,cell=211:x:50,"
                   "label=psg") == O::Added));
  BOOST_TEST(shapes.size() == 11u);
  for (int k = 0; k <= static_cast<int>(ShapeKind::Grid); ++k)
    BOOST_TEST(shapes.count(static_cast<ShapeKind>(k)) >= 1u, kindName(static_cast<ShapeKind>(k)));

  const auto* pt = shapes.find(ShapeKind::Point, "alpha's nextpt");
  BOOST_REQUIRE(pt);
  BOOST_TEST(std::get<XYPoint>(pt->shape).x() == 60);
  BOOST_TEST(std::get<XYPoint>(pt->shape).get_vertex_color() == "red");
  const auto* rp = shapes.find(ShapeKind::RangePulse, "archie_ping");
  BOOST_REQUIRE(rp);
  BOOST_TEST(std::get<XYRangePulse>(rp->shape).radius == 50);
  BOOST_TEST(std::get<XYRangePulse>(rp->shape).duration == 6);
}

BOOST_FIXTURE_TEST_CASE(bad_strings_are_refused_and_kept_out, Fixture) {
  using O = GeoShapes::Outcome;
  BOOST_TEST((post("VIEW_POINT", "x=1,label=nope") == O::Bad));
  BOOST_TEST((post("VIEW_POLYGON", "pts={a,b:c,d},label=p") == O::Bad));
  BOOST_TEST((post("VIEW_RANGE_PULSE", "x=1,y=2,label=no_radius") == O::Bad));
  BOOST_TEST((post("VIEW_CIRCLE", "x=1,y=2,radius=3,colour=red") == O::Bad));
  BOOST_TEST(shapes.size() == 0u);
}

BOOST_FIXTURE_TEST_CASE(a_known_label_replaces_and_active_false_erases, Fixture) {
  using O = GeoShapes::Outcome;
  BOOST_TEST((post("VIEW_SEGLIST", "pts={0,0:10,0},label=a") == O::Added));
  BOOST_TEST((post("VIEW_SEGLIST", "pts={0,-5:10,-5:20,-5},label=a") == O::Replaced));
  BOOST_TEST(shapes.size() == 1u);
  BOOST_TEST(std::get<XYSegList>(shapes.find(ShapeKind::SegList, "a")->shape).size() == 3u);
  // The same label on another kind is another object.
  BOOST_TEST((post("VIEW_POINT", "x=1,y=1,label=a") == O::Added));
  BOOST_TEST(shapes.size() == 2u);
  // The helm's erase: whatever vertices, active=false, the label.
  BOOST_TEST((post("VIEW_SEGLIST", "pts={0,0},active=false,label=a") == O::Erased));
  BOOST_TEST(!shapes.find(ShapeKind::SegList, "a"));
  BOOST_TEST((post("VIEW_POINT", "x=0,y=0,active=false,label=a") == O::Erased));
  BOOST_TEST(shapes.size() == 0u);
  // An erase of something never seen is no new object.
  BOOST_TEST((post("VIEW_POLYGON", "pts={},active=false,label=zz") == O::Unknown));
  BOOST_TEST(shapes.size() == 0u);
  std::vector<std::string> removed;
  BOOST_TEST(log.removedSince(0, removed));
  BOOST_TEST(removed.size() == 2u);
}

BOOST_FIXTURE_TEST_CASE(a_duration_drops_the_object_unless_reposted, Fixture) {
  post("VIEW_CIRCLE", "x=0,y=0,radius=85,label=alert_abe,duration=3", 100);
  post("VIEW_POINT", "x=0,y=0,label=stay", 100);
  BOOST_TEST(shapes.expire(102.9) == 0u);
  // Reposted at 102: lives until 105.
  post("VIEW_CIRCLE", "x=0,y=0,radius=85,label=alert_abe,duration=3", 102);
  BOOST_TEST(shapes.expire(104.5) == 0u);
  BOOST_TEST(shapes.expire(105.1) == 1u);
  BOOST_TEST(!shapes.find(ShapeKind::Circle, "alert_abe"));
  BOOST_TEST(shapes.find(ShapeKind::Point, "stay"));
  BOOST_TEST(shapes.expire(1e9) == 0u);
}

BOOST_FIXTURE_TEST_CASE(pulses_end_after_their_own_duration_and_fade, Fixture) {
  post("VIEW_RANGE_PULSE", "x=0,y=0,radius=50,duration=6,fill=0.9,label=ping", 10);
  post("VIEW_COMMS_PULSE", "sx=0,sy=0,tx=10,ty=0,label=msg", 10);  // default duration 3 s
  const auto& rp = std::get<XYRangePulse>(shapes.find(ShapeKind::RangePulse, "ping")->shape);
  auto half = rp.frameAt(3);
  BOOST_REQUIRE(half);
  BOOST_TEST(half->radius == 25);
  BOOST_TEST(half->opacity == 0.5);
  BOOST_TEST(!rp.frameAt(6.5));
  BOOST_TEST(shapes.expire(13.5) == 1u);  // the comms pulse
  BOOST_TEST(shapes.expire(16.5) == 1u);  // the range pulse
  BOOST_TEST(shapes.size() == 0u);
}

BOOST_FIXTURE_TEST_CASE(unlabeled_objects_accumulate_up_to_a_bound, Fixture) {
  for (int i = 0; i < 5; ++i) post("VIEW_POINT", "x=" + std::to_string(i) + ",y=0");
  BOOST_TEST(shapes.count(ShapeKind::Point) == 5u);
  for (size_t i = 0; i < GeoShapes::kMaxUnlabeled + 10; ++i) post("VIEW_POINT", "x=1,y=1");
  BOOST_TEST(shapes.count(ShapeKind::Point) == GeoShapes::kMaxUnlabeled);
}

BOOST_FIXTURE_TEST_CASE(markers_are_keyed_by_type_and_label, Fixture) {
  post("VIEW_MARKER", "type=efield,x=100,y=20,label=a");
  post("VIEW_MARKER", "type=square,x=0,y=0,label=a");
  BOOST_TEST(shapes.count(ShapeKind::Marker) == 2u);
  post("VIEW_MARKER", "type=efield,x=5,y=5,label=a");
  BOOST_TEST(shapes.count(ShapeKind::Marker) == 2u);
  BOOST_TEST(std::get<XYMarker>(shapes.find(ShapeKind::Marker, "efield/a")->shape).get_vx() == 5);
}

BOOST_FIXTURE_TEST_CASE(a_grid_delta_changes_cells_of_a_known_grid, Fixture) {
  post("VIEW_GRID", "pts={0,0:20,0:20,20:0,20},cell_size=10,cell_vars=x:0,label=g");
  BOOST_TEST((shapes.postGridDelta("label=g,cell=1:x:7", 1) == GeoShapes::Outcome::Replaced));
  const auto& g = std::get<XYConvexGrid>(shapes.find(ShapeKind::Grid, "g")->shape);
  BOOST_TEST(g.value(1, 0) == 7);
  BOOST_TEST((shapes.postGridDelta("label=nogrid,cell=1:x:7", 1) == GeoShapes::Outcome::Unknown));
}
