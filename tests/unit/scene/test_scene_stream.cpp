// What a page is sent: a full scene first, then only changes, trails by appending.
#include <boost/test/unit_test.hpp>

#include "Scene.h"
#include "SceneStream.h"
#include "TextContains.h"

using moos::test::contains;

namespace {}  // namespace

BOOST_AUTO_TEST_CASE(a_page_gets_the_whole_scene_then_only_what_changed) {
  Scene scene;
  scene.handleMail("VIEW_POLYGON", "pts={0,0:10,0:10,10},label=p", "", 0);
  scene.handleMail("NODE_REPORT_LOCAL", "NAME=abe,X=1,Y=2,HDG=90,TYPE=kayak", "", 0);
  SceneStream::Client c;
  std::string first = SceneStream::update(scene, 0, c);
  BOOST_TEST(contains(first, "\"full\":true"));
  BOOST_TEST(contains(first, "\"polygon:p\""));
  BOOST_TEST(contains(first, "\"vehicle:abe\""));
  BOOST_TEST(contains(first, "\"trail:abe\""));
  BOOST_TEST(SceneStream::update(scene, 0.1, c).empty());

  scene.handleMail("NODE_REPORT_LOCAL", "NAME=abe,X=3,Y=4,HDG=90,TYPE=kayak", "", 0.25);
  std::string second = SceneStream::update(scene, 0.25, c);
  BOOST_TEST(contains(second, "\"full\":false"));
  BOOST_TEST(contains(second, "\"vehicle:abe\""));
  BOOST_TEST(!contains(second, "\"polygon:p\""));
  BOOST_TEST(contains(second, "\"app\":{\"trail:abe\":[3,4]}"));

  scene.handleMail("VIEW_POLYGON", "pts={0,0},active=false,label=p", "", 0.3);
  std::string third = SceneStream::update(scene, 0.3, c);
  BOOST_TEST(contains(third, "\"del\":[\"polygon:p\"]"));
}

BOOST_AUTO_TEST_CASE(a_vehicle_new_to_the_page_comes_with_its_trail_item) {
  Scene scene;
  SceneStream::Client c;
  SceneStream::update(scene, 0, c);  // the page's first, empty, scene
  scene.handleMail("NODE_REPORT_LOCAL", "NAME=abe,X=1,Y=2,HDG=90,TYPE=kayak", "", 1);
  std::string msg = SceneStream::update(scene, 1, c);
  BOOST_TEST(contains(msg, "\"trail:abe\":{"));
  BOOST_TEST(!contains(msg, "\"app\":{\"trail"));
  scene.handleMail("NODE_REPORT_LOCAL", "NAME=abe,X=5,Y=2,HDG=90,TYPE=kayak", "", 2);
  BOOST_TEST(contains(SceneStream::update(scene, 2, c), "\"app\":{\"trail:abe\":[5,2]}"));
}

BOOST_AUTO_TEST_CASE(a_settings_change_sends_everything_again) {
  Scene scene;
  scene.handleMail("VIEW_POINT", "x=1,y=1,label=a", "", 0);
  SceneStream::Client c;
  SceneStream::update(scene, 0, c);
  std::string why;
  scene.settings().set("point_viewable_all", "false", why);
  scene.settingsChanged();
  std::string msg = SceneStream::update(scene, 0, c);
  BOOST_TEST(contains(msg, "\"full\":true"));
  BOOST_TEST(!contains(msg, "point:a"));
}

BOOST_AUTO_TEST_CASE(pulses_are_resent_while_they_fade_then_dropped) {
  Scene scene;
  scene.handleMail("VIEW_RANGE_PULSE", "x=0,y=0,radius=50,duration=4,label=ping", "", 10);
  SceneStream::Client c;
  SceneStream::update(scene, 10, c);
  BOOST_TEST(contains(SceneStream::update(scene, 11, c), "range_pulse:ping"));
  BOOST_TEST(contains(SceneStream::update(scene, 12, c), "range_pulse:ping"));
  scene.update(14.5);
  std::string gone = SceneStream::update(scene, 14.5, c);
  BOOST_TEST(contains(gone, "\"del\":[\"range_pulse:ping\"]"));
}
