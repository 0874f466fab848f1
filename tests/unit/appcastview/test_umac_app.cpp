#include <boost/test/unit_test.hpp>

#include "AppUnitTest.h"
#include "InProcessComms.h"
#include "UMAC.h"
#include "appcast_samples.h"

using moos::test::contains;

namespace {
const char* kMission = "Community = shoreside\nProcessConfig = uMAC\n{\n  AppTick = 4\n}\n";

struct Started {
  UMAC app;
  InProcessComms comms{"uMAC_12", "shoreside"};
  explicit Started(const std::vector<std::string>& args = {"uMAC"}) {
    app.SetCommandLine(AppCommandLine::parse(args));
    BOOST_REQUIRE(app.StartUp("uMAC_12", MissionFile::fromString(kMission, "s.moos"), comms));
    comms.Connect();
    app.Step();
  }
  void hear(const AppCast& cast) {
    comms.Deliver("APPCAST", cast.serialize(), cast.getProcName());
    app.Step();
  }
};
}  // namespace

BOOST_AUTO_TEST_CASE(asks_everyone_at_start_and_every_new_node) {
  Started s;
  BOOST_TEST(s.comms.Subscriptions().has("APPCAST"));
  const std::string all = "node=all,app=all,duration=3.0,key=uMAC_12:all,thresh=any";
  BOOST_TEST(moos::test::postedValues(s.comms, "APPCAST_REQ").front() == all);
  BOOST_TEST(moos::test::postedValues(s.comms, "APPCAST_REQ_ALL").front() == all);
  // The events mode's standing request for run warnings went out too.
  BOOST_TEST(contains(moos::test::postedValues(s.comms, "APPCAST_REQ").back(),
                      "key=uMAC_12:app,thresh=run_warning"));

  s.hear(makeCast("abe", "pHelmIvP", 3));
  BOOST_TEST(moos::test::postedValues(s.comms, "APPCAST_REQ_ABE") ==
             std::vector<std::string>{"node=abe,app=all,duration=3.0,key=uMAC_12:all,thresh=any"});
  s.hear(makeCast("abe", "pNodeReporter", 3));
  BOOST_TEST(moos::test::postedValues(s.comms, "APPCAST_REQ_ABE").size() ==
             1u);  // only a new node is asked
}

BOOST_AUTO_TEST_CASE(keys_pick_a_node_and_an_app_and_the_screen_follows) {
  Started s;
  s.hear(makeCast("shoreside", "pLogger", 1));
  s.hear(makeCast("abe", "pHelmIvP", 5, 0, 1, "Helm Decision: DRIVE\n"));
  BOOST_TEST(contains(s.app.Screen(), "uMAC_12: Nodes (2)"), s.app.Screen());
  BOOST_TEST(contains(s.app.Screen(), "b   abe        1   0   1"), s.app.Screen());
  s.app.Type("b");
  BOOST_TEST(contains(s.app.Screen(), "uMAC_12: Node: abe"), s.app.Screen());
  s.app.Type("a");
  BOOST_TEST(contains(s.app.Screen(), "Helm Decision: DRIVE"), s.app.Screen());
  s.hear(makeCast("abe", "pHelmIvP", 6, 0, 1, "Helm Decision: PARK\n"));
  BOOST_TEST(contains(s.app.Screen(), "Helm Decision: PARK"), s.app.Screen());
  BOOST_TEST(contains(s.app.Screen(), "Total AppCasts: 3"));
}

BOOST_AUTO_TEST_CASE(paused_on_the_command_line_sends_only_the_discovery_request) {
  Started s({"uMAC", "--paused"});
  BOOST_TEST((s.app.View().refresh == RefreshMode::Paused));
  BOOST_TEST(moos::test::postedValues(s.comms, "APPCAST_REQ") ==
             std::vector<std::string>{"node=all,app=all,duration=3.0,key=uMAC_12:all,thresh=any"});
  BOOST_TEST(contains(s.app.Screen(), "PAUSED"));
}

BOOST_AUTO_TEST_CASE(mail_that_is_not_an_appcast_is_ignored) {
  Started s;
  s.comms.Deliver("APPCAST", "not an appcast at all");
  s.comms.Deliver("APPCAST", 3.0);
  s.app.Step();
  BOOST_TEST(s.app.Tree().received() == 0u);
}
