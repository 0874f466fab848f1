// OSMesa pictures of a fixed scene, checked by their pixels: the vehicle's color where the
// vehicle is, a polygon's edge where it should be, the background elsewhere.
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "PngCodec.h"
#include "SceneRenderer.h"

namespace {

struct Fixed {
  Scene scene;
  SceneView view;  // 1 m a pixel, (0,0) at the centre of a 200x200 picture
  Fixed() {
    view.cx = 0, view.cy = 0, view.mpp = 1;
    std::string why;
    scene.settings().set("datum_viewable", "false", why);
    scene.settings().set("trails_viewable", "false", why);
    scene.handleMail("VIEW_POLYGON",
                     "pts={-80,-80:-20,-80:-20,-20:-80,-20},label=box,edge_color=green,"
                     "edge_size=3,vertex_size=0",
                     "", 0);
    scene.handleMail("NODE_REPORT_LOCAL", "NAME=abe,X=50,Y=40,HDG=0,TYPE=kayak,LENGTH=20", "", 0);
  }
};

// Pixel of local (x,y) in a picture of `view`.
const uint8_t* pixel(const Image& img, const SceneView& v, double x, double y) {
  const int px = static_cast<int>(std::floor((x - v.cx) / v.mpp + img.width / 2.0));
  const int py = static_cast<int>(std::floor(img.height / 2.0 - (y - v.cy) / v.mpp));
  return img.at(px, py);
}

bool is(const uint8_t* p, int r, int g, int b, int tol = 8) {
  return std::abs(p[0] - r) <= tol && std::abs(p[1] - g) <= tol && std::abs(p[2] - b) <= tol;
}

}  // namespace

BOOST_FIXTURE_TEST_CASE(the_vehicle_is_drawn_in_its_color_at_its_place, Fixed) {
  SceneRenderer r;
  Image img = r.render(scene, view, 200, 200, 0);
  BOOST_REQUIRE(!img.empty());
  BOOST_TEST(is(pixel(img, view, 50, 40), 255, 0, 0));   // the active vehicle: red
  BOOST_TEST(is(pixel(img, view, 50, 46), 255, 0, 0));   // towards its bow (north)
  BOOST_TEST(!is(pixel(img, view, 58, 40), 255, 0, 0));  // a kayak is slim
  // Count red pixels: a 20 m kayak at 1 m a pixel covers a few dozen.
  int red = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) red += is(img.at(x, y), 255, 0, 0);
  BOOST_TEST(red > 20);
  BOOST_TEST(red < 120);
  // Elsewhere the background gray (back_shade 0.55).
  BOOST_TEST(is(pixel(img, view, 80, -80), 140, 140, 140));
}

BOOST_FIXTURE_TEST_CASE(the_polygon_edge_is_where_its_vertices_say, Fixed) {
  SceneRenderer r;
  Image img = r.render(scene, view, 200, 200, 0);
  const uint8_t* green = pixel(img, view, -50, -20);  // on the top edge
  BOOST_TEST(is(green, 0, 128, 0, 20));
  BOOST_TEST(is(pixel(img, view, -20, -50), 0, 128, 0, 20));  // right edge
  BOOST_TEST(is(pixel(img, view, -50, -50), 140, 140, 140));  // inside: no fill
  BOOST_TEST(is(pixel(img, view, -50, -10), 140, 140, 140));  // 10 m outside
}

BOOST_FIXTURE_TEST_CASE(pan_and_zoom_move_things_on_the_picture, Fixed) {
  SceneRenderer r;
  SceneView zoomed{50, 40, 0.25};  // centred on the vehicle, 4x closer
  Image img = r.render(scene, zoomed, 200, 200, 0);
  BOOST_TEST(is(img.at(100, 100), 255, 0, 0));
  BOOST_TEST(is(img.at(100, 70), 255, 0, 0));  // 7.5 m north of the centre, still the kayak
  // Through the PNG it is the same picture.
  auto back = decodePng(encodePng(img));
  BOOST_REQUIRE(back);
  BOOST_TEST(is(back->at(100, 100), 255, 0, 0));
}

BOOST_FIXTURE_TEST_CASE(a_filled_concave_polygon_and_hash_marks, Fixed) {
  std::string why;
  scene.settings().set("hash_viewable", "true", why);
  scene.settings().set("hash_delta", "50", why);
  scene.settings().set("hash_shade", "1.0", why);
  // An L shape: the notch at (60..90, -30..-60) stays background.
  scene.handleMail("VIEW_POLYGON",
                   "pts={30,-90:90,-90:90,-60:60,-60:60,-30:30,-30},label=ell,"
                   "fill_color=blue,fill_transparency=1,edge_size=0,vertex_size=0",
                   "", 0);
  SceneRenderer r;
  Image img = r.render(scene, view, 200, 200, 0);
  BOOST_TEST(is(pixel(img, view, 40, -40), 0, 0, 255));
  BOOST_TEST(is(pixel(img, view, 80, -80), 0, 0, 255));
  BOOST_TEST(!is(pixel(img, view, 80, -40), 0, 0, 255));
  // The x=50 hash line lies on a pixel boundary: one of the two columns shows it.
  BOOST_TEST((is(pixel(img, view, 49.5, 70), 255, 255, 255) ||
              is(pixel(img, view, 50.5, 70), 255, 255, 255)));
  BOOST_TEST(is(pixel(img, view, 25, 70), 140, 140, 140));
}

BOOST_AUTO_TEST_CASE(a_geo_image_is_drawn_under_the_scene) {
  auto g = std::make_shared<GeoImage>();
  g->image = Image(2, 2);
  const uint8_t colors[4][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {255, 255, 0}};
  for (int i = 0; i < 4; ++i) {
    uint8_t* p = g->image.at(i % 2, i / 2);
    p[0] = colors[i][0], p[1] = colors[i][1], p[2] = colors[i][2], p[3] = 255;
  }
  g->x_west = -100, g->x_east = 100, g->y_south = -100, g->y_north = 100;
  Scene scene;
  std::string why;
  scene.settings().set("datum_viewable", "false", why);
  SceneRenderer r;
  r.setBackground(g);
  Image img = r.render(scene, SceneView{0, 0, 1}, 200, 200, 0);
  // The image's first row is its north edge.
  BOOST_TEST(is(img.at(20, 20), 255, 0, 0, 40));      // north-west
  BOOST_TEST(is(img.at(180, 180), 255, 255, 0, 40));  // south-east
  scene.settings().set("tiff_viewable", "false", why);
  img = r.render(scene, SceneView{0, 0, 1}, 200, 200, 0);
  BOOST_TEST(is(img.at(20, 20), 140, 140, 140));
}
