// The viewer's drawing settings: values, toggles, snapping, unknown names.
#include <boost/test/unit_test.hpp>

#include "Scene.h"
#include "SceneDrawing.h"

BOOST_AUTO_TEST_CASE(settings_take_documented_values_and_refuse_others) {
  SceneSettings s;
  std::string why;
  BOOST_TEST(s.set("polygon_viewable_labels", "false", why));
  BOOST_TEST(!s.geo[static_cast<int>(ShapeKind::Polygon)].labels);
  BOOST_TEST(s.set("Vehicles.Name_Color", "green", why));
  BOOST_TEST(s.vehicles_name_color == "green");
  BOOST_TEST(s.set("hash_delta", "120", why));
  BOOST_TEST(s.hash_delta == 100);  // snapped to a legal value
  BOOST_TEST(s.set("vehicles_shape_scale", "500", why));
  BOOST_TEST(s.vehicles_shape_scale == 100);  // clipped
  BOOST_TEST(s.set("seglist_edge_width", "2.0", why));
  BOOST_TEST(s.geo[static_cast<int>(ShapeKind::SegList)].edge_width == 2.0);
  BOOST_TEST(s.set("tiff_file", "forrest19.tif", why));
  BOOST_TEST(s.set("tiff_file", "MIT_SP.tif", why));
  BOOST_TEST(s.tiff_files.size() == 2u);
  BOOST_TEST(!s.set("vehicles_name_mode", "loud", why));
  BOOST_TEST(why.find("vehicles_name_mode") != std::string::npos);
  BOOST_TEST(!s.set("vehicles_active_color", "nocolor", why));
  BOOST_TEST(!s.set("no_such_setting", "1", why));
  BOOST_TEST(!s.known("no_such_setting"));
  BOOST_TEST(s.known("datum_size"));
}

BOOST_AUTO_TEST_CASE(a_toggle_flips_a_bool_and_switches_drawing_off) {
  Scene scene;
  scene.handleMail("VIEW_POLYGON", "pts={0,0:10,0:10,10},label=p", "", 0);
  std::string why;
  const auto& entry = scene.shapes().entries().begin()->second;
  BOOST_TEST(drawShape("polygon:p", entry, scene.settings(), 0).has_value());
  BOOST_TEST(scene.settings().set("polygon_viewable_all", "toggle", why));
  BOOST_TEST(!drawShape("polygon:p", entry, scene.settings(), 0).has_value());
  BOOST_TEST(scene.settings().set("polygon_viewable_all", "toggle", why));
  BOOST_TEST(drawShape("polygon:p", entry, scene.settings(), 0).has_value());
}

BOOST_AUTO_TEST_CASE(object_hints_win_over_kind_settings_over_defaults) {
  Scene scene;
  std::string why;
  scene.settings().set("seglist_edge_color", "red", why);
  scene.handleMail("VIEW_SEGLIST", "pts={0,0:10,0},label=a", "", 0);
  scene.handleMail("VIEW_SEGLIST", "pts={0,0:10,0},label=b,edge_color=blue,edge_size=3", "", 0);
  auto a =
      drawShape("seglist:a", *scene.shapes().find(ShapeKind::SegList, "a"), scene.settings(), 0);
  auto b =
      drawShape("seglist:b", *scene.shapes().find(ShapeKind::SegList, "b"), scene.settings(), 0);
  BOOST_TEST(a->prims[0].edge.hex() == "#ff0000");
  BOOST_TEST(b->prims[0].edge.hex() == "#0000ff");
  BOOST_TEST(b->prims[0].width == 3);
  // msg replaces the label text.
  scene.handleMail("VIEW_POINT", "x=1,y=2,label=k,msg=bingo", "", 0);
  auto p = drawShape("point:k", *scene.shapes().find(ShapeKind::Point, "k"), scene.settings(), 0);
  BOOST_TEST(p->prims.back().text == "bingo");
  scene.settings().set("point_viewable_labels", "false", why);
  p = drawShape("point:k", *scene.shapes().find(ShapeKind::Point, "k"), scene.settings(), 0);
  BOOST_TEST((p->prims.back().kind != Primitive::Kind::Text));
}
