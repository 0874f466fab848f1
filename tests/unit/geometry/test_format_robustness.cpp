// Random and mangled inputs to every geometry parser and to the node-report parser's
// geometry-like cousins: they must return (invalid or valid) objects, never crash or hang.
#include <boost/test/unit_test.hpp>
#include <random>

#include "XYFormatUtils.h"

namespace {
const char* kSeeds[] = {
    "pts={60,-40:60,-160:150,-160:180,-100:150,-40},label=foxtrot,type=top",
    "format=lawnmower, x=0, y=40, height=60, width=180, lane_width=15, rows=north-south",
    "format=radial, x=0, y=40, radius=60, pts=6, snap=1",
    "format=ellipse, x=0, y=40, degs=45, pts=14, snap=1, major=100, minor=70",
    "format,radial:60,-40:radius,60:pts,8:snap,1:label,home",
    "x=5,y=10,ang=45,mag=20,head_size=12",
    "pts={5,5:30,10:90,-20},ray=45,ray_len=10",
    "type=efield,x=100,y=20,scale=4.3,label=alpha,color=red,width=4.5",
    "x=60, y=-40, z=12, label=home"};
const char kAlphabet[] = "{}[]():,=.-+0123456789eExyptsabcdfghijklmnoqrsuvwz \"\t";

void parseAll(const std::string& s) {
  (void)string_to_point(s).get_spec();
  (void)string_to_seglist(s).get_spec();
  (void)string_to_poly(s).get_spec();
  (void)string_to_poly_general(s).get_spec();
  (void)string_to_circle(s).get_spec();
  (void)string_to_vector(s).get_spec();
  (void)string_to_seglr(s).get_spec();
  (void)string_to_marker(s).get_spec();
}
}  // namespace

BOOST_AUTO_TEST_CASE(mutated_guide_examples) {
  std::mt19937 rng(20261216);
  for (const char* seed : kSeeds) {
    for (int i = 0; i < 400; ++i) {
      std::string s = seed;
      const int edits = 1 + static_cast<int>(rng() % 6);
      for (int e = 0; e < edits && !s.empty(); ++e) {
        const size_t at = rng() % s.size();
        switch (rng() % 3) {
          case 0:
            s.erase(at, 1);
            break;
          case 1:
            s.insert(at, 1, kAlphabet[rng() % (sizeof(kAlphabet) - 1)]);
            break;
          default:
            s[at] = kAlphabet[rng() % (sizeof(kAlphabet) - 1)];
            break;
        }
      }
      parseAll(s);
    }
  }
  BOOST_TEST(true);
}

BOOST_AUTO_TEST_CASE(extreme_values) {
  // Huge counts and tiny lane widths are refused instead of allocating without bound.
  BOOST_TEST(string_to_poly("format=radial, x=0, y=0, radius=10, pts=4000000000").size() == 0u);
  BOOST_TEST(string_to_seglist("format=lawnmower, x=0, y=0, width=1e9, height=10, lane_width=1e-9")
                 .size() == 0u);
  parseAll("x=1e400,y=-1e400");
  BOOST_TEST(!string_to_point("x=1e400,y=0").valid());
  BOOST_TEST(string_to_seglist("pts={1e400,0:1,1}").size() == 0u);
  parseAll("x=nan,y=inf,radius=inf");
  parseAll(std::string(100000, '{'));
  parseAll(std::string(100000, ':'));
  BOOST_TEST(true);
}
