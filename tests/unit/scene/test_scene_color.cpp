#include <boost/test/unit_test.hpp>

#include "SceneColor.h"

BOOST_AUTO_TEST_CASE(the_guides_equivalent_forms_of_darkblue_are_one_color) {
  for (const char* s : {"darkblue", "DarkBlue", "dark_blue", "hex:00,00,8b", "0,0,0.545"}) {
    auto c = parseColor(s);
    BOOST_REQUIRE_MESSAGE(c, s);
    BOOST_TEST(c->hex() == "#00008b", s);
  }
}

BOOST_AUTO_TEST_CASE(other_delimiters_and_gray_shades) {
  BOOST_TEST(parseColor("hex:ff%00%00")->hex() == "#ff0000");
  BOOST_TEST(parseColor("1$1$0")->hex() == "#ffff00");
  BOOST_TEST(parseColor("gray70")->hex() == "#b3b3b3");
  BOOST_TEST(parseColor("dodger_blue")->hex() == "#1e90ff");
  BOOST_TEST(parseColor("lime_green")->hex() == "#32cd32");
}

BOOST_AUTO_TEST_CASE(invisible_aliases_and_bad_colors) {
  for (const char* s : {"invisible", "empty", "off", "OFF"}) BOOST_TEST(parseColor(s)->invisible);
  BOOST_TEST(!parseColor("notacolor"));
  BOOST_TEST(!parseColor("1,2,3"));  // fractions above 1
  BOOST_TEST(!parseColor("hex:00,00"));
  BOOST_TEST(!parseColor(""));
  BOOST_TEST(colorOr("bogus", SceneColor{0, 1, 0}).hex() == "#00ff00");
}
