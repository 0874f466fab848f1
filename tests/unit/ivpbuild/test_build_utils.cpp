#include <boost/test/unit_test.hpp>

#include "BuildUtils.h"

namespace {

IvPDomain helm() {
  IvPDomain d;
  d.addDomain("course", 0, 359, 360);
  d.addDomain("speed", 0, 3, 16);
  d.addDomain("depth", 0, 500, 101);
  return d;
}

struct Row {
  int request, edge_x, edge_y, edge_z, actual;
};

int actualPieces(const IvPDomain& d, const IvPBox& piece) {
  int n = 1;
  for (unsigned int i = 0; i < d.size(); ++i) {
    int e = piece.pt(i, 1) + 1;
    n *= (d.getVarPoints(i) + e - 1) / e;
  }
  return n;
}

}  // namespace

BOOST_AUTO_TEST_CASE(sub_domains) {
  IvPDomain d = helm();
  IvPDomain depth = subDomain(d, "depth");
  BOOST_REQUIRE_EQUAL(depth.size(), 1u);
  BOOST_CHECK_EQUAL(depth.getVarPoints(0), 101u);
  BOOST_CHECK_EQUAL(depth.getVarHigh(0), 500);
  BOOST_CHECK_EQUAL(subDomain(d, "depth,foo").size(), 0u);
  BOOST_CHECK(subDomain(d, "course,speed,depth") == d);
  IvPDomain cs = subDomain(d, "speed, course");  // order follows the original
  BOOST_REQUIRE_EQUAL(cs.size(), 2u);
  BOOST_CHECK_EQUAL(cs.getVarName(0), "course");
  BOOST_CHECK_EQUAL(subDomain(d, "").size(), 0u);
}

BOOST_AUTO_TEST_CASE(uniform_piece_table_6) {
  IvPDomain d;
  d.addDomain("x", 200, 299, 1000);
  d.addDomain("y", 0, 999, 1000);
  const Row rows[] = {{63, 112, 143, 0, 63},   {64, 125, 125, 0, 64},  {500, 46, 46, 0, 484},
                      {512, 44, 46, 0, 506},   {1000, 32, 33, 0, 992}, {1024, 32, 32, 0, 1024},
                      {1025, 32, 32, 0, 1024}, {4000, 16, 16, 0, 3969}};
  for (const Row& r : rows) {
    IvPBox p = buildUniformPiece(d, r.request);
    BOOST_TEST_CONTEXT("request " << r.request) {
      BOOST_CHECK_EQUAL(p.pt(0, 1) + 1, r.edge_x);
      BOOST_CHECK_EQUAL(p.pt(1, 1) + 1, r.edge_y);
      BOOST_CHECK_EQUAL(actualPieces(d, p), r.actual);
      BOOST_CHECK_EQUAL(makeUniformTiles(domainToBox(d), p).size(), static_cast<size_t>(r.actual));
    }
  }
}

BOOST_AUTO_TEST_CASE(uniform_piece_table_7) {
  IvPDomain d;
  d.addDomain("x", 200, 299, 1000);
  d.addDomain("y", 0, 999, 1000);
  d.addDomain("z", 0, 99, 100);
  // The guide prints the 1000 row's piece as 44x46x50, but its own 22/22/2 pieces per
  // edge (and its 968 total) need 46x46x50: ceil(1000/44) would be 23 pieces.
  const Row rows[] = {{100, 100, 100, 100, 100},
                      {200, 72, 72, 100, 196},
                      {1000, 46, 46, 50, 968},
                      {7500, 23, 24, 25, 7392}};
  for (const Row& r : rows) {
    IvPBox p = buildUniformPiece(d, r.request);
    BOOST_TEST_CONTEXT("request " << r.request) {
      BOOST_CHECK_EQUAL(p.pt(0, 1) + 1, r.edge_x);
      BOOST_CHECK_EQUAL(p.pt(1, 1) + 1, r.edge_y);
      BOOST_CHECK_EQUAL(p.pt(2, 1) + 1, r.edge_z);
      BOOST_CHECK_EQUAL(actualPieces(d, p), r.actual);
    }
  }
}

BOOST_AUTO_TEST_CASE(uniform_piece_small_domains) {
  IvPDomain d;
  d.addDomain("x", 0, 30, 31);
  d.addDomain("y", -50, 50, 21);
  for (int request = 35; request <= 39; ++request) {
    IvPBox p = buildUniformPiece(d, request);
    BOOST_CHECK_EQUAL(p.pt(0, 1) + 1, 5);
    BOOST_CHECK_EQUAL(p.pt(1, 1) + 1, 5);
    BOOST_CHECK_EQUAL(actualPieces(d, p), 35);
  }
  IvPDomain g;
  g.addDomain("x", -250, 250, 501);
  g.addDomain("y", -250, 250, 501);
  BOOST_CHECK_EQUAL(actualPieces(g, buildUniformPiece(g, 50)), 49);
  BOOST_CHECK_EQUAL(actualPieces(g, buildUniformPiece(g, 25)), 25);
  BOOST_CHECK_EQUAL(actualPieces(g, buildUniformPiece(g, 1)), 1);
  BOOST_CHECK_EQUAL(actualPieces(g, buildUniformPiece(g, 0)), 1);
  IvPDomain one;
  one.addDomain("a", 1, 1, 1);
  one.addDomain("b", 0, 9, 10);
  BOOST_CHECK_EQUAL(actualPieces(one, buildUniformPiece(one, 100)), 10);
}

BOOST_AUTO_TEST_CASE(tiles_cover_the_region) {
  IvPBox region(2), shape(2);
  region.setPTS(0, 10, 24);
  region.setPTS(1, 5, 14);
  shape.setPTS(0, 0, 1);
  shape.setPTS(1, 0, 1);
  std::vector<IvPBox> tiles = makeUniformTiles(region, shape);
  BOOST_CHECK_EQUAL(tiles.size(), 8u * 5u);
  double volume = 0;
  for (const IvPBox& t : tiles) volume += t.volume();
  BOOST_CHECK_EQUAL(volume, region.volume());
  BOOST_CHECK(makeUniformTiles(region, IvPBox(3)).empty());
}
