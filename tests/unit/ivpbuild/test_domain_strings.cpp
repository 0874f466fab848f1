#include <boost/test/unit_test.hpp>
#include <random>

#include "DomainStrings.h"

namespace {

// The guide's example domain for ch. 12.1.2-12.1.3.
IvPDomain xy() {
  IvPDomain d;
  d.addDomain("x", 0, 30, 31);
  d.addDomain("y", -50, 50, 21);
  return d;
}

int edge(const IvPBox& b, int d) { return b.pt(d, 1) - b.pt(d, 0) + 1; }

}  // namespace

BOOST_AUTO_TEST_CASE(piece_shapes) {
  IvPBox s;
  std::string err;
  BOOST_REQUIRE(stringToPieceShape("discrete @ x:5,y:5", xy(), s, err));
  BOOST_CHECK_EQUAL(edge(s, 0), 5);
  BOOST_CHECK_EQUAL(edge(s, 1), 5);
  BOOST_REQUIRE(stringToPieceShape("native @ x:5,y:25", xy(), s, err));
  BOOST_CHECK_EQUAL(edge(s, 0), 5);
  BOOST_CHECK_EQUAL(edge(s, 1), 5);
  BOOST_REQUIRE(stringToPieceShape("native @ x:5,y:22.6", xy(), s, err));
  BOOST_CHECK_EQUAL(edge(s, 1), 5);
  BOOST_REQUIRE(stringToPieceShape("native @ x:5,y:22.4", xy(), s, err));
  BOOST_CHECK_EQUAL(edge(s, 1), 4);
  BOOST_REQUIRE(stringToPieceShape("native @ x:5,y:22.5", xy(), s, err));
  BOOST_CHECK_EQUAL(edge(s, 1), 5);
  BOOST_REQUIRE(stringToPieceShape("native @ x:6,y:20", xy(), s, err));
  BOOST_CHECK_EQUAL(edge(s, 0), 6);
  BOOST_CHECK_EQUAL(edge(s, 1), 4);
  BOOST_REQUIRE(stringToPieceShape("discrete @ x:3", xy(), s, err));
  BOOST_CHECK_EQUAL(edge(s, 1), 21);  // a variable left out spans its edge
}

BOOST_AUTO_TEST_CASE(points) {
  IvPBox a, b;
  std::string err;
  BOOST_REQUIRE(stringToPoint("discrete @ x:22,y:12", xy(), a, err));
  BOOST_REQUIRE(stringToPoint("native @ x:22,y:10", xy(), b, err));
  BOOST_CHECK(a == b);
  BOOST_CHECK_EQUAL(a.pt(1, 0), 12);
  BOOST_REQUIRE(stringToPoint("native @ x:21.6,y:11", xy(), b, err));  // nearest point
  BOOST_CHECK(a == b);
  BOOST_CHECK(!stringToPoint("discrete @ x:22", xy(), b, err));
  BOOST_CHECK(!stringToPoint("discrete @ x:22,y:21", xy(), b, err));
}

BOOST_AUTO_TEST_CASE(regions) {
  IvPBox a, b, c, d, e;
  std::string err;
  BOOST_REQUIRE(stringToRegion("native @ x:10:24,y:-25:20", xy(), a, err));
  BOOST_REQUIRE(stringToRegion("discrete @ x:10:24,y:5:14", xy(), b, err));
  BOOST_REQUIRE(stringToRegion("native @ x:9.01:24.99, y:-29.99:24.99", xy(), c, err));
  BOOST_CHECK(a == b);
  BOOST_CHECK(a == c);
  BOOST_CHECK_EQUAL(a.pt(0, 0), 10);
  BOOST_CHECK_EQUAL(a.pt(1, 1), 14);
  BOOST_REQUIRE(stringToRegion("native @ x:10:24, y:-25:50", xy(), d, err));
  BOOST_REQUIRE(stringToRegion("native @ x:10:24, y:-25:50000", xy(), e, err));
  BOOST_CHECK(d == e);
  BOOST_CHECK_EQUAL(d.pt(1, 1), 20);
}

BOOST_AUTO_TEST_CASE(bad_strings) {
  IvPBox b;
  std::string err;
  const char* shapes[] = {
      "x:5,y:5",           "continuous @ x:5", "discrete @ z:5", "discrete @ x:5,x:4",
      "discrete @ x:five", "discrete @ x:2.5", "discrete @ x:0", "discrete @",
      "discrete @ x:1:2"};
  for (const char* s : shapes) {
    err.clear();
    BOOST_CHECK_MESSAGE(!stringToPieceShape(s, xy(), b, err), s);
    BOOST_CHECK(!err.empty());
  }
  BOOST_CHECK(!stringToRegion("native @ x:100:200", xy(), b, err));  // empty after clipping
  BOOST_CHECK(!stringToRegion("native @ x:5", xy(), b, err));
  BOOST_CHECK(!stringToRegion("native @ x:5.2:5.8", xy(), b, err));  // no point inside
}

BOOST_AUTO_TEST_CASE(random_text_never_crashes) {
  std::mt19937 rng(5);
  const std::string alphabet = "discretenative@xy:,.-0123456789 ";
  for (int i = 0; i < 5000; ++i) {
    std::string text;
    int n = std::uniform_int_distribution<int>(0, 30)(rng);
    for (int k = 0; k < n; ++k)
      text += alphabet[std::uniform_int_distribution<size_t>(0, alphabet.size() - 1)(rng)];
    IvPBox b;
    std::string err;
    if (stringToRegion(text, xy(), b, err)) {
      BOOST_CHECK_LE(b.pt(0, 0), b.pt(0, 1));
      BOOST_CHECK_LT(b.pt(0, 1), 31);
    }
    if (stringToPieceShape(text, xy(), b, err)) BOOST_CHECK_GE(b.pt(1, 1), 0);
    stringToPoint(text, xy(), b, err);
  }
}
