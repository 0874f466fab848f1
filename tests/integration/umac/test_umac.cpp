// uMAC against a real MOOSDB with a real appcasting app (users guide 90.3): driven on a
// pseudo-terminal with keys, as a user does, and read from a pipe, as a script does. The
// requests it posts are checked on the wire.
#include <sys/wait.h>
#include <unistd.h>

#include <boost/test/unit_test.hpp>

#include "CommunityMission.h"
#include "PtyProcess.h"
#include "TestProcess.h"
#include "TextContains.h"
#include "WireTestClient.h"

using moos::test::TestProcess;
using moos::test::WireTestClient;

using moos::test::contains;

namespace {

// A community "umactest" with uProcessWatch watching for a process that never comes, so its
// appcast carries a run warning.
struct Community {
  moos::test::CommunityMission m{
      "umactest", "ProcessConfig = uProcessWatch\n{\n  AppTick = 4\n  watch = pNeverThere\n}\n"};
  TestProcess watch{"uProcessWatch", {m.path()}};
};

}  // namespace

BOOST_AUTO_TEST_CASE(on_a_terminal_keys_pick_the_node_and_app_and_show_its_appcast) {
  Community c;
  PtyProcess mac("uMAC", {c.m.path()});
  BOOST_REQUIRE(mac.waitForOutput("Nodes (1)", 15));
  BOOST_REQUIRE(mac.waitForOutput("umactest", 10));
  BOOST_CHECK(contains(mac.output(), "\033[2J"));  // each screen replaces the last
  BOOST_CHECK(contains(mac.output(), "\033[7mEVENTS"));
  mac.mark();
  mac.type("a");
  BOOST_REQUIRE(mac.waitForOutput("Node: umactest", 5));
  BOOST_REQUIRE(mac.waitForOutput("uProcessWatch", 5));
  mac.mark();
  mac.type("a");
  BOOST_REQUIRE(mac.waitForOutput("uProcessWatch umactest", 5));
  BOOST_CHECK(mac.waitForOutput("pNeverThere", 5));
  mac.mark();
  mac.type("h");
  BOOST_CHECK(mac.waitForOutput("Ctrl-C    Quit", 5));
  mac.mark();
  mac.type("h");
  BOOST_CHECK(mac.waitForOutput("uProcessWatch umactest", 5));
  mac.mark();
  mac.type(" ");
  BOOST_CHECK(mac.waitForOutput("PAUSED", 5));
  mac.mark();
  mac.type("n");
  BOOST_CHECK(mac.waitForOutput("ID  Node", 5));
  mac.type("\003");  // Ctrl-C
  auto status = mac.waitExit(5);
  BOOST_REQUIRE(status);
  BOOST_CHECK(WIFSIGNALED(*status) || WIFEXITED(*status));
}

BOOST_AUTO_TEST_CASE(its_requests_follow_the_selection_on_the_wire) {
  Community c;
  WireTestClient w(c.m.port());
  w.handshake("req_listener");
  w.registerVar("APPCAST_REQ");
  w.registerVar("APPCAST_REQ_ALL");
  PtyProcess mac("uMAC", {c.m.path(), "--alias=uMAC_watcher"});
  BOOST_REQUIRE(mac.waitForOutput("a   umactest", 15));
  bool discovery = false, broadcast = false, all = false;
  w.collect(
      [&](const CMOOSMsg& m) {
        const std::string v = m.GetString();
        if (m.GetKey() == "APPCAST_REQ" && contains(v, "key=uMAC_watcher:all,thresh=any"))
          discovery = true;
        if (m.GetKey() == "APPCAST_REQ" && contains(v, "key=uMAC_watcher:app,thresh=run_warning"))
          broadcast = true;
        if (m.GetKey() == "APPCAST_REQ_ALL") all = true;
        return discovery && broadcast && all;
      },
      10);
  BOOST_CHECK(discovery);
  BOOST_CHECK(broadcast);
  BOOST_CHECK(all);
  mac.type("a");
  BOOST_REQUIRE(mac.waitForOutput("Node: umactest", 5));
  mac.type("a");
  const std::string selected =
      "node=umactest,app=uProcessWatch,duration=3.0,key=uMAC_watcher:sel,thresh=any";
  auto sel = w.collect([&](const CMOOSMsg& m) { return m.GetString() == selected; }, 10);
  BOOST_CHECK(!sel.empty() && sel.back().GetString() == selected);
  // Paused: the periodic requests stop (one may still be on its way when the key lands).
  mac.type(" ");
  BOOST_REQUIRE(mac.waitForOutput("PAUSED", 5));
  w.collect([](const CMOOSMsg&) { return false; }, 1.5);
  for (const CMOOSMsg& m : w.collect([](const CMOOSMsg&) { return false; }, 2.5))
    BOOST_CHECK_MESSAGE(!contains(m.GetString(), ":app,") && !contains(m.GetString(), ":sel,"),
                        m.GetKey() << " = " << m.GetString());
}

BOOST_AUTO_TEST_CASE(in_a_pipe_screens_follow_one_another_without_escapes) {
  Community c;
  TestProcess mac("uMAC", {c.m.path(), "--reports=3"});
  auto status = mac.waitExit(20);
  BOOST_REQUIRE(status);
  BOOST_CHECK(WIFEXITED(*status) && WEXITSTATUS(*status) == 0);
  const std::string out = mac.output();
  BOOST_TEST_MESSAGE(out);
  BOOST_CHECK(contains(out, "uMAC_"));  // a random suffix
  BOOST_CHECK(contains(out, ": Nodes (1)"));
  BOOST_CHECK(contains(out, "a   umactest"));
  BOOST_CHECK(!contains(out, "\033["));
}
