// The uField handshake end to end (users guide ch. 93-94): a vehicle community and a
// shoreside, each a real MOOSDB at time warp 10 with pHostInfo and its broker, linked by a
// relay that does what pShare does with the brokers' PSHARE_CMD requests (ShareRelay.h).
#include <boost/test/unit_test.hpp>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <memory>
#include <tuple>
#include <utility>

#include "MBUtils.h"
#include "MOOSDBProcess.h"
#include "ShareRelay.h"
#include "TestProcess.h"
#include "WireTestClient.h"

using moos::test::MOOSDBProcess;
using moos::test::TestProcess;
using moos::test::WireTestClient;

namespace {
// Route labels of the two communities' (simulated) pShare inputs: never bound.
const std::string kShoreRoute = "localhost:60000";
const std::string kAbeRoute = "localhost:60001";

// A mission file removed with its owner (moved-from ones own nothing).
struct TempFile {
  std::string path;
  explicit TempFile(std::string p) : path(std::move(p)) {}
  TempFile(TempFile&& o) noexcept : path(std::move(o.path)) { o.path.clear(); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  TempFile& operator=(TempFile&&) = delete;
  ~TempFile() {
    if (!path.empty()) std::remove(path.c_str());
  }
};

TempFile missionFor(const MOOSDBProcess& db, const std::string& community,
                    const std::string& blocks) {
  return TempFile(moos::test::writeTempFile(
      "ServerHost = 127.0.0.1\nServerPort = " + std::to_string(db.port()) +
          "\nCommunity = " + community +
          "\nMOOSTimeWarp = 10\nTERM_REPORTING = false\n\n"
          "ProcessConfig = pHostInfo\n{\n  AppTick = 2\n  default_hostip_force = localhost\n}\n" +
          blocks,
      ".moos"));
}

const CMOOSMsg* find(const std::vector<CMOOSMsg>& mail, const std::string& key) {
  for (const CMOOSMsg& m : mail)
    if (m.GetKey() == key) return &m;
  return nullptr;
}
}  // namespace

// Waits until the share of `src` toward `route`, asked for in `community`, is in place.
using ShareReady = std::function<bool(const std::string& community, const std::string& src,
                                      const std::string& route)>;

// The fleet of the two tests: the apps of both communities as processes (the MOOSDBs and
// whatever links them already run), then the checks a user would make.
void checkHandshake(MOOSDBProcess& shore_db, MOOSDBProcess& abe_db, const ShareReady& ready) {
  TempFile shore = missionFor(shore_db, "shoreside",
                              "ProcessConfig = uFldShoreBroker\n{\n  AppTick = 4\n"
                              "  qbridge = DEPLOY\n  bridge = src=UP_LOITER_$N, "
                              "alias=UP_LOITER\n}\n");
  TempFile abe = missionFor(abe_db, "abe",
                            "ProcessConfig = uFldNodeBroker\n{\n  AppTick = 4\n"
                            "  try_shore_host = pshare_route=" +
                                kShoreRoute +
                                "\n"
                                "  bridge = src=NODE_REPORT_LOCAL, alias=NODE_REPORT\n}\n");
  WireTestClient shore_watch(shore_db.port());
  shore_watch.handshake("uShoreWatch");
  for (const char* v : {"NODE_BROKER_PING", "NODE_REPORT", "UFSB_NODE_COUNT"})
    shore_watch.registerVar(v);
  WireTestClient abe_watch(abe_db.port());
  abe_watch.handshake("uAbeWatch");
  for (const char* v : {"NODE_BROKER_ACK", "NODE_PSHARE_VARS", "DEPLOY", "UP_LOITER"})
    abe_watch.registerVar(v);

  TestProcess shore_info("pHostInfo", {shore.path});
  TestProcess shore_broker("uFldShoreBroker", {shore.path});
  TestProcess abe_info("pHostInfo", {abe.path});
  TestProcess abe_broker("uFldNodeBroker", {abe.path});

  // The ping crosses to the shoreside as NODE_BROKER_PING, with abe's host information.
  const auto shore_mail =
      shore_watch.collect([](const CMOOSMsg& m) { return m.GetKey() == "NODE_BROKER_PING"; }, 20);
  const CMOOSMsg* ping = find(shore_mail, "NODE_BROKER_PING");
  BOOST_REQUIRE_MESSAGE(ping, "no ping reached the shoreside: " + abe_broker.output());
  BOOST_TEST(strBegins(ping->GetString(),
                       "community=abe,hostip=localhost,port_db=" + std::to_string(abe_db.port()) +
                           ",port_udp=60001,pshare_iroutes=" + kAbeRoute + ",timewarp=10,time="),
             ping->GetString());

  // The ack comes back as NODE_BROKER_ACK; then the vehicle asks for its bridges.
  const auto abe_mail =
      abe_watch.collect([](const CMOOSMsg& m) { return m.GetKey() == "NODE_PSHARE_VARS"; }, 20);
  const CMOOSMsg* ack = find(abe_mail, "NODE_BROKER_ACK");
  BOOST_REQUIRE_MESSAGE(ack, "no ack reached abe: " + shore_broker.output());
  BOOST_TEST(strBegins(ack->GetString(), "community=shoreside,hostip=localhost,port_db=" +
                                             std::to_string(shore_db.port()) +
                                             ",port_udp=60000,pshare_iroutes=" + kShoreRoute +
                                             ",timewarp=10,status=ok,key=0,id="),
             ack->GetString());
  BOOST_REQUIRE(find(abe_mail, "NODE_PSHARE_VARS"));
  BOOST_TEST(find(abe_mail, "NODE_PSHARE_VARS")->GetString() ==
             "NODE_REPORT,REALMCAST,WATCHCAST,REALMCAST_CHANNELS,APPCAST,NODE_PSHARE_VARS");

  // A node report posted on the vehicle arrives at the shoreside as NODE_REPORT.
  BOOST_REQUIRE(ready("abe", "NODE_REPORT_LOCAL", kShoreRoute));
  WireTestClient abe_poke(abe_db.port());
  abe_poke.handshake("pNodeReporter");
  abe_poke.notify("NODE_REPORT_LOCAL", std::string("NAME=abe,X=1,Y=2,SPD=0,HDG=0,TYPE=kayak"));
  const auto reports =
      shore_watch.collect([](const CMOOSMsg& m) { return m.GetKey() == "NODE_REPORT"; }, 10);
  BOOST_REQUIRE(find(reports, "NODE_REPORT"));
  BOOST_TEST(find(reports, "NODE_REPORT")->GetString() ==
             "NAME=abe,X=1,Y=2,SPD=0,HDG=0,TYPE=kayak");

  // DEPLOY_ALL and UP_LOITER_1 ($N = abe is the first node) posted in the shoreside reach abe.
  BOOST_REQUIRE(ready("shoreside", "DEPLOY_ALL", kAbeRoute));
  BOOST_REQUIRE(ready("shoreside", "UP_LOITER_1", kAbeRoute));
  BOOST_REQUIRE(ready("shoreside", "DEPLOY_ABE", kAbeRoute));
  WireTestClient shore_poke(shore_db.port());
  shore_poke.handshake("uPokeDB");
  shore_poke.notify("DEPLOY_ALL", std::string("true"));
  shore_poke.notify("UP_LOITER_1", std::string("speed=2.8"));
  const auto cmds =
      abe_watch.collect([](const CMOOSMsg& m) { return m.GetKey() == "UP_LOITER"; }, 10);
  BOOST_REQUIRE(find(cmds, "DEPLOY"));
  BOOST_TEST(find(cmds, "DEPLOY")->GetString() == "true");
  BOOST_REQUIRE(find(cmds, "UP_LOITER"));
  BOOST_TEST(find(cmds, "UP_LOITER")->GetString() == "speed=2.8");
}

BOOST_AUTO_TEST_CASE(a_vehicle_and_a_shoreside_find_each_other_through_a_relay) {
  MOOSDBProcess shore_db({"--moos_time_warp=10"}, "Community = shoreside\n");
  MOOSDBProcess abe_db({"--moos_time_warp=10"}, "Community = abe\n");
  ShareRelay relay({{kShoreRoute, shore_db.port()}, {kAbeRoute, abe_db.port()}});
  checkHandshake(shore_db, abe_db,
                 [&relay](const std::string&, const std::string& src, const std::string& route) {
                   return relay.waitForShare(src, route, 10);
                 });
}

// The same fleet linked by two real pShares through a pShareHub (LCM's tcpq provider: no
// multicast or root needed), each listening on its community's route.
BOOST_AUTO_TEST_CASE(a_vehicle_and_a_shoreside_find_each_other_through_pshare) {
  TestProcess hub("pShareHub", {"--port=0"});
  const std::string marker = "pShareHub listening on 127.0.0.1:";
  BOOST_REQUIRE(hub.waitForOutput(marker, 10));
  const std::string out = hub.output();
  const std::string transport =
      "tcpq://127.0.0.1:" +
      std::to_string(std::atoi(out.c_str() + out.find(marker) + marker.size()));

  MOOSDBProcess shore_db({"--moos_time_warp=10"}, "Community = shoreside\n");
  MOOSDBProcess abe_db({"--moos_time_warp=10"}, "Community = abe\n");
  std::map<std::string, std::unique_ptr<WireTestClient>> summaries;
  std::vector<std::unique_ptr<TempFile>> missions;
  std::vector<std::unique_ptr<TestProcess>> pshares;
  for (auto [community, db, route] :
       {std::tuple{"shoreside", &shore_db, kShoreRoute}, std::tuple{"abe", &abe_db, kAbeRoute}}) {
    auto& watch = summaries[community];
    watch = std::make_unique<WireTestClient>(db->port());
    watch->handshake("uShareWatch");
    watch->registerVar("PSHARE_INPUT_SUMMARY");
    watch->registerVar("PSHARE_OUTPUT_SUMMARY");
    missions.push_back(std::make_unique<TempFile>(
        missionFor(*db, community,
                   "ProcessConfig = pShare\n{\n  transport = " + transport +
                       "\n  input = route = " + route + "\n}\n")));
    pshares.push_back(
        std::make_unique<TestProcess>("pShare", std::vector<std::string>{missions.back()->path}));
    const auto mail =
        watch->collect([](const CMOOSMsg& m) { return m.GetKey() == "PSHARE_INPUT_SUMMARY"; }, 10);
    BOOST_REQUIRE_MESSAGE(find(mail, "PSHARE_INPUT_SUMMARY"), pshares.back()->errorOutput());
  }
  // pShare's own account of its shares: PSHARE_OUTPUT_SUMMARY lists "SRC->DEST:ROUTE".
  auto ready = [&](const std::string& community, const std::string& src, const std::string& route) {
    bool seen = false;
    summaries[community]->collect(
        [&](const CMOOSMsg& m) {
          if (m.GetKey() != "PSHARE_OUTPUT_SUMMARY") return false;
          const std::string s = m.GetString();
          const size_t at = s.find(src + "->");
          seen = at != std::string::npos && s.find(route, at) != std::string::npos;
          return seen;
        },
        10);
    return seen;
  };
  checkHandshake(shore_db, abe_db, ready);
}
