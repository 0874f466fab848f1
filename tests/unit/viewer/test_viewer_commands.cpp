// Buttons, the Action menu, the mouse contexts and the commander into posts (guide 45.2.3,
// 46.13-46.15).
#include <boost/test/unit_test.hpp>

#include "ViewerCommands.h"

namespace {

std::string text(const std::vector<Poke>& pokes) {
  std::string s;
  for (const Poke& p : pokes) s += p.var + "=" + p.value + (p.numeric ? "(d)" : "") + ";";
  return s;
}

}  // namespace

BOOST_AUTO_TEST_CASE(a_button_takes_its_label_and_pairs_from_several_lines) {
  ViewerButtons b;
  std::string why;
  BOOST_TEST(*ViewerButtons::index("button_one") == 1);
  BOOST_TEST(*ViewerButtons::index("BUTTON_TWO") == 2);
  BOOST_TEST(*ViewerButtons::index("button_20") == 20);
  BOOST_TEST(*ViewerButtons::index("button_twenty") == 20);
  BOOST_TEST(!ViewerButtons::index("button_zero"));
  BOOST_REQUIRE(b.add(1, "DEPLOY # DEPLOY=true", why));
  BOOST_REQUIRE(b.add(1, "MOOS_MANUAL_OVERRIDE=false # RETURN=false", why));
  BOOST_REQUIRE(b.add(2, "STATION_KEEP=false # LOITER=true # RETURN=false", why));
  BOOST_REQUIRE(b.add(2, "RETURN # RETURN=true # STATION_KEEP=false", why));
  BOOST_TEST(b.buttons().at(1).label == "DEPLOY");
  BOOST_TEST(b.buttons().at(2).label == "RETURN");
  BOOST_TEST(text(b.press(1, 0)) == "DEPLOY=true;MOOS_MANUAL_OVERRIDE=false;RETURN=false;");
  BOOST_TEST(text(b.press(2, 0)) ==
             "STATION_KEEP=false;LOITER=true;RETURN=false;RETURN=true;STATION_KEEP=false;");
  BOOST_TEST(b.press(7, 0).empty());
  BOOST_TEST(!b.add(3, "LABEL # =nothing", why));
}

BOOST_AUTO_TEST_CASE(button_values_are_doubles_when_numeric_and_strings_when_quoted) {
  ViewerButtons b;
  std::string why;
  b.add(3, "PERMUTE # UTS_FORWARD=0", why);
  b.add(4, "SLOWER # WPT_UPDATE=speed=1.5", why);
  b.add(5, "ID # ID=\"7\"", why);
  auto p = b.press(3, 0);
  BOOST_TEST(p[0].numeric);
  BOOST_TEST(p[0].number == 0);
  BOOST_TEST(text(b.press(4, 0)) == "WPT_UPDATE=speed=1.5;");
  p = b.press(5, 0);
  BOOST_TEST(!p[0].numeric);
  BOOST_TEST(p[0].value == "7");
}

BOOST_AUTO_TEST_CASE(bix_counts_every_button_click_from_zero_and_utc_is_the_time) {
  ViewerButtons b;
  std::string why;
  b.add(1, "A # COUNT=[$BIX] # TAG=click_$[BIX]", why);
  b.add(2, "B # WHEN=[$UTC]", why);
  auto p = b.press(1, 0);
  BOOST_TEST(p[0].numeric);  // alone, the macro is a number
  BOOST_TEST(p[0].number == 0);
  BOOST_TEST(p[1].value == "click_0");
  p = b.press(2, 1700000000.1234);
  BOOST_TEST(p[0].numeric);
  BOOST_TEST(p[0].value == "1700000000.123");
  BOOST_TEST(b.press(1, 0)[0].number == 2);
}

BOOST_AUTO_TEST_CASE(actions_with_a_menu_key_post_together) {
  ViewerActions a;
  std::string why;
  BOOST_REQUIRE(a.add("MENU_KEY=deploy # DEPLOY = true # RETURN = false", false, why));
  BOOST_REQUIRE(a.add("MENU_KEY=deploy # MOOS_MANUAL_OVERRIDE=false", true, why));
  BOOST_REQUIRE(a.add("RETURN=true", false, why));
  BOOST_REQUIRE(a.add("BEARING_POINT = \"name=bng-line # line_pct=50\"", false, why));
  BOOST_REQUIRE(
      a.add("UP_LOITER = polygon = format=radial, x=0, y=-75, radius=40, pts=6", false, why));
  BOOST_TEST(a.items().size() == 6u);
  BOOST_TEST(a.items()[2].separator_after);
  BOOST_TEST(!a.items()[1].separator_after);
  BOOST_TEST(text(a.choose(1)) == "DEPLOY=true;RETURN=false;MOOS_MANUAL_OVERRIDE=false;");
  BOOST_TEST(text(a.choose(3)) == "RETURN=true;");
  BOOST_TEST(text(a.choose(4)) == "BEARING_POINT=name=bng-line # line_pct=50;");
  BOOST_TEST(text(a.choose(5)) ==
             "UP_LOITER=polygon = format=radial, x=0, y=-75, radius=40, pts=6;");
  BOOST_TEST(!a.add("MENU_KEY=x", false, why));
}

BOOST_AUTO_TEST_CASE(a_left_click_posts_the_generic_click_and_the_selected_context) {
  ClickContexts c;
  std::string why;
  c.add(ClickContexts::kLeft, "return_point", "RETURN_$[UP_VNAME_CLOSEST] = true", why);
  c.add(ClickContexts::kLeft, "return_point",
        "RETURN_UPDATES_$[UP_VNAME_CLOSEST] = points=$[XPOS],$[YPOS]", why);
  c.add(ClickContexts::kLeft, "station", "STATION_KEEP_$[UP_VNAME_CLOSEST] = true", why);
  c.add(ClickContexts::kLeft, "", "CLICKED = vname=$(VNAME),ix=$(IX)", why);
  BOOST_TEST((c.keys(ClickContexts::kLeft) == std::vector<std::string>{"return_point", "station"}));
  ClickInfo w;
  w.x = 87.23, w.y = 99.81, w.lat = 43.8248027, w.lon = -70.3290334;
  w.active = "henry", w.closest = "gilda";
  BOOST_TEST(text(c.click(ClickContexts::kLeft, "return_point", w)) ==
             "MVIEWER_LCLICK=x=87.2,y=99.8,lat=43.82480270,lon=-70.32903340,vname=henry,counter=1;"
             "RETURN_GILDA=true;RETURN_UPDATES_GILDA=points=87.2,99.8;CLICKED=vname=henry,ix=0;");
  // no-action: only the generic post and the keyless entries; the counters go on.
  BOOST_TEST(text(c.click(ClickContexts::kLeft, "no-action", w)) ==
             "MVIEWER_LCLICK=x=87.2,y=99.8,lat=43.82480270,lon=-70.32903340,vname=henry,counter=2;"
             "CLICKED=vname=henry,ix=1;");
}

BOOST_AUTO_TEST_CASE(the_guides_macro_forms_and_index_starts) {
  ClickContexts c;
  std::string why;
  c.setIndexStart(ClickContexts::kRight, 5);
  c.add(ClickContexts::kRight, "", "LOITER_POINT = lat=$[LAT], lon=$[LON]", why);
  c.add(ClickContexts::kRight, "", "P = x=[$X],y=[$Y],b=$(BIX),h=${HDG}", why);
  c.add(ClickContexts::kRight, "",
        "BEARING_POINT = name=bng-line$(X)-$(Y) # bearing_point=$(X),$(Y)", why);
  ClickInfo w;
  w.x = 10.46, w.y = -20.6, w.lat = 43.1, w.lon = -70.2, w.heading = 135;
  auto p = c.click(ClickContexts::kRight, "", w);
  BOOST_REQUIRE(p.size() == 4u);
  BOOST_TEST(p[0].var == "MVIEWER_RCLICK");
  BOOST_TEST(p[1].value == "lat=43.10000000, lon=-70.20000000");
  BOOST_TEST(p[2].value == "x=10,y=-21,b=5,h=135.0");
  BOOST_TEST(p[3].value == "name=bng-line10--21 # bearing_point=10,-21");
  // A keyed line without a pair (Bravo's `left_context = return_point`) only names a key.
  BOOST_TEST(c.add(ClickContexts::kLeft, "", "return_point", why));
  BOOST_TEST((c.keys(ClickContexts::kLeft) == std::vector<std::string>{"return_point"}));
}

BOOST_AUTO_TEST_CASE(commander_posts_to_all_a_vehicle_or_the_shore) {
  Commander cmd;
  std::string why;
  BOOST_REQUIRE(cmd.add("label=DEPLOY, var=DEPLOY,  sval=true,  receivers=all:$(VNAMES)", why));
  BOOST_REQUIRE(
      cmd.add("label=DEPLOY, var=MOOS_MANUAL_OVERRIDE, sval=false, receivers=all:$(VNAMES)", why));
  BOOST_REQUIRE(cmd.add("label=PERMUTE, var=UTS_FORWARD,  dval=0,  receivers=shore", why));
  BOOST_REQUIRE(cmd.add(
      "label=STATION, var=STATION_KEEP, sval=true, receivers=all:$(VNAMES), color=pink", why));
  const std::vector<std::string> vehicles = {"abe", "ben"};
  BOOST_TEST((cmd.labels("ben", vehicles) == std::vector<std::string>{"DEPLOY", "STATION"}));
  BOOST_TEST(text(cmd.press("DEPLOY", "all", vehicles)) ==
             "DEPLOY_ALL=true;MOOS_MANUAL_OVERRIDE_ALL=false;");
  BOOST_TEST(text(cmd.press("DEPLOY", "ben", vehicles)) ==
             "DEPLOY_BEN=true;MOOS_MANUAL_OVERRIDE_BEN=false;");
  BOOST_TEST(text(cmd.press("PERMUTE", "shore", vehicles)) == "UTS_FORWARD=0(d);");
  BOOST_TEST(!cmd.add("label=X, var=Y", why));
}
