// pRealm with a real MOOSDB and a real app (users guide ch. 68): it announces its channels,
// answers a realmcast request for the app's channel with realmcasts paced in real time,
// answers a watch request with watchcasts as the variable changes, and appcasts on request.
#include <boost/test/unit_test.hpp>

#include "CommunityMission.h"
#include "RealmCast.h"
#include "TestProcess.h"
#include "TextContains.h"
#include "WatchCast.h"
#include "WireTestClient.h"

using moos::test::TestProcess;
using moos::test::WireTestClient;

using moos::test::contains;

namespace {

struct Community {
  moos::test::CommunityMission m{"realmtest",
                                 "ProcessConfig = uProcessWatch\n{\n  AppTick = 4\n}\n"
                                 "ProcessConfig = pRealm\n{\n  AppTick = 10\n"
                                 "  relcast_interval = 0.8\n}\n"};
  TestProcess watch{"uProcessWatch", {m.path()}};
  TestProcess realm{"pRealm", {m.path()}};
};

// A line of `text` that starts with `first` and holds `then`.
bool lineWith(const std::string& text, const std::string& first, const std::string& then) {
  for (size_t at = text.find("\n" + first); at != std::string::npos;
       at = text.find("\n" + first, at + 1))
    if (text.substr(at + 1, text.find('\n', at + 1) - at - 1).find(then) != std::string::npos)
      return true;
  return false;
}

std::string joined(const RealmCast& c) {
  std::string out;
  for (const std::string& l : c.lines) out += l + "\n";
  return out;
}

}  // namespace

BOOST_AUTO_TEST_CASE(channels_realmcasts_watchcasts_and_its_appcast) {
  Community c;
  WireTestClient viewer(c.m.port());
  viewer.handshake("pMarineViewer");
  viewer.registerVar("REALMCAST_CHANNELS");
  viewer.registerVar("REALMCAST");
  viewer.registerVar("WATCHCAST");
  viewer.registerVar("APPCAST");

  // The channels name the DB, pRealm itself and uProcessWatch once the DB has summarised them.
  auto got = viewer.collect(
      [](const CMOOSMsg& m) {
        return m.GetKey() == "REALMCAST_CHANNELS" && contains(m.GetString(), "uProcessWatch,");
      },
      20);
  BOOST_REQUIRE(!got.empty() && got.back().GetKey() == "REALMCAST_CHANNELS");
  const std::string channels = got.back().GetString();
  BOOST_TEST(channels.rfind("node=realmtest#channels=MOOSDB_realmtest,", 0) == 0u, channels);
  BOOST_TEST(contains(channels, "pRealm,"), channels);
  BOOST_TEST(contains(channels, "pMarineViewer,"), channels);  // the viewer is an app too

  // A 3 s request for uProcessWatch's channel: realmcasts every 0.8 s of real time.
  viewer.notify("REALMCAST_REQ", std::string("client=pmv,duration=3,nocom,proc=uProcessWatch"));
  std::vector<RealmCast> casts;
  for (const CMOOSMsg& m : viewer.collect([](const CMOOSMsg&) { return false; }, 4.5))
    if (m.GetKey() == "REALMCAST")
      if (auto cast = RealmCast::parse(m.GetString())) casts.push_back(*cast);
  BOOST_REQUIRE(!casts.empty());
  BOOST_TEST(casts.size() >= 2u);  // floor(3 / 0.8) = 3, give or take a tick at the edges
  BOOST_TEST(casts.size() <= 4u);
  BOOST_TEST(casts.front().node == "realmtest");
  BOOST_TEST(casts.front().proc == "uProcessWatch");
  BOOST_TEST(casts.back().count == casts.front().count + casts.size() - 1);
  const std::string text = joined(casts.back());
  BOOST_TEST(contains(text, "Subscriptions"), text);
  BOOST_TEST(contains(text, "Publications"), text);
  BOOST_TEST(lineWith(text, "DB_CLIENTS ", " MOOSDB_realmtest "), text);  // uProcessWatch reads it
  BOOST_TEST(contains(text, "PROC_WATCH_SUMMARY"), text);
  BOOST_TEST(!contains(text, "Comm"), text);

  // A watch: the variable's post comes back as a watchcast.
  viewer.notify("REALMCAST_REQ", std::string("client=pmv,duration=5,vars=PROC_WATCH_SUMMARY"));
  auto w = viewer.collect([](const CMOOSMsg& m) { return m.GetKey() == "WATCHCAST"; }, 10);
  BOOST_REQUIRE(!w.empty() && w.back().GetKey() == "WATCHCAST");
  auto cast = WatchCast::parse(w.back().GetString());
  BOOST_REQUIRE(cast);
  BOOST_TEST(cast->var == "PROC_WATCH_SUMMARY");
  BOOST_TEST(cast->source == "uProcessWatch");
  BOOST_TEST(cast->node == "realmtest");

  // Its appcast, on request, shows the community and the casts it made.
  viewer.notify("APPCAST_REQ",
                std::string("node=all,app=pRealm,duration=3.0,key=test:app,thresh=any"));
  auto a = viewer.collect(
      [](const CMOOSMsg& m) {
        return m.GetKey() == "APPCAST" && contains(m.GetString(), "proc=pRealm") &&
               contains(m.GetString(), "Total WatchCasts: 1");
      },
      10);
  BOOST_REQUIRE(!a.empty() && a.back().GetKey() == "APPCAST");
  const std::string appcast = a.back().GetString();
  BOOST_TEST(contains(appcast, "MOOSDB Name: MOOSDB_realmtest"), appcast);
  BOOST_TEST(contains(appcast, "Client pmv, new pipe: uProcessWatch"), appcast);
  BOOST_TEST(contains(appcast, "Client pmv, new pipe: vars=PROC_WATCH_SUMMARY"), appcast);
}
