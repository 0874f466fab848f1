#include <algorithm>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>

#include "MOOSDBProcess.h"
#include "TestProcess.h"
#include "WireTestClient.h"

using moos::test::MOOSDBProcess;
using moos::test::TestProcess;
using moos::test::WireTestClient;
using moos::test::writeTempFile;

namespace {

const char* kBhv =
    "initialize DEPLOY = false\n"
    "set MODE = ACTIVE {\n  DEPLOY = true\n} INACTIVE\n"
    "Behavior = BHV_ConstantSpeed\n{\n  name = spd\n  condition = MODE == ACTIVE\n"
    "  speed = 1.2\n  duration = no-time-limit\n}\n"
    "Behavior = BHV_ConstantHeading\n{\n  name = hdg\n  condition = MODE == ACTIVE\n"
    "  heading = 135\n  duration = no-time-limit\n}\n";

// A helm on its own DB, plus a wire client watching the helm's outputs.
struct HelmRun {
  MOOSDBProcess db;
  std::string bhv_path;
  std::string moos_path;
  std::unique_ptr<TestProcess> helm;
  std::unique_ptr<WireTestClient> client;

  explicit HelmRun(const std::string& extra_config = "", const std::string& bhv = kBhv,
                   const std::string& extra_blocks = "") {
    bhv_path = writeTempFile(bhv, ".bhv");
    moos_path = writeTempFile("ServerHost = localhost\nServerPort = " + std::to_string(db.port()) +
                                  "\nCommunity = alpha\n"
                                  "ProcessConfig = pHelmIvP\n{\n  AppTick = 10\n  CommsTick = 10\n"
                                  "  domain = course:0:359:360\n  domain = speed:0:4:21\n" +
                                  extra_config + "}\n" + extra_blocks,
                              ".moos");
    helm = std::make_unique<TestProcess>("pHelmIvP", std::vector<std::string>{moos_path, bhv_path});
    BOOST_REQUIRE_MESSAGE(helm->waitForOutput("pHelmIvP is Running", 10),
                          helm->output() + helm->errorOutput());
    client = std::make_unique<WireTestClient>(db.port());
    BOOST_REQUIRE_EQUAL(client->handshake("tester").GetMsgType(), 'W');
    for (const char* var :
         {"IVPHELM_STATE", "DESIRED_SPEED", "DESIRED_HEADING", "IVPHELM_ALLSTOP", "MODE", "DEPLOY"})
      client->registerVar(var);
  }
  ~HelmRun() {
    client.reset();
    helm.reset();
    std::remove(bhv_path.c_str());
    std::remove(moos_path.c_str());
  }

  // Whether a message satisfying `match` arrived since the last mark(), waiting up to
  // `timeout` seconds for it. Every message read is kept, so waiting for one value never
  // loses another that came first.
  bool waitFor(const std::function<bool(const CMOOSMsg&)>& match, double timeout = 10) {
    for (size_t i = m_from; i < m_seen.size(); ++i)
      if (match(m_seen[i])) return true;
    const auto mail = client->collect(match, timeout);
    m_seen.insert(m_seen.end(), mail.begin(), mail.end());
    return std::any_of(mail.begin(), mail.end(), match);
  }
  bool waitFor(const std::string& key, const std::string& value, double timeout = 10) {
    return waitFor(
        [&](const CMOOSMsg& m) {
          return m.GetKey() == key && m.IsString() && m.GetString() == value;
        },
        timeout);
  }
  bool waitFor(const std::string& key, double value, double timeout = 10) {
    return waitFor(
        [&](const CMOOSMsg& m) {
          return m.GetKey() == key && m.IsDouble() && std::abs(m.GetDouble() - value) < 1e-9;
        },
        timeout);
  }
  // Later waits only consider mail read from now on.
  void mark() { m_from = m_seen.size(); }

  std::vector<CMOOSMsg> m_seen;
  size_t m_from = 0;
};

}  // namespace

BOOST_AUTO_TEST_CASE(parks_then_drives_on_manual_override) {
  HelmRun run;
  BOOST_CHECK(run.helm->output().find("InitializeBehavior: found dynamic behavior "
                                      "BHV_ConstantSpeed") != std::string::npos);
  BOOST_CHECK(run.waitFor("IVPHELM_STATE", "PARK"));
  BOOST_CHECK(run.waitFor("DEPLOY", "false"));  // the helm's initialize

  run.mark();
  run.client->notify("MOOS_MANUAL_OVERRIDE", "false");
  BOOST_CHECK(run.waitFor("IVPHELM_STATE", "DRIVE"));
  BOOST_CHECK(run.waitFor("IVPHELM_ALLSTOP", "NothingToDo"));
  BOOST_CHECK(run.waitFor("MODE", "INACTIVE"));

  run.mark();
  run.client->notify("DEPLOY", "true");
  BOOST_CHECK(run.waitFor("DESIRED_SPEED", 1.2));
  BOOST_CHECK(run.waitFor("DESIRED_HEADING", 135.0));
  BOOST_CHECK(run.waitFor("IVPHELM_ALLSTOP", "clear"));

  run.mark();
  run.client->notify("MOOS_MANUAL_OVERRIDE", "true");
  BOOST_CHECK(run.waitFor("IVPHELM_ALLSTOP", "ManualOverride"));
  BOOST_CHECK(run.waitFor("IVPHELM_STATE", "PARK"));
}

BOOST_AUTO_TEST_CASE(start_in_drive_and_malconfig) {
  {
    HelmRun run("  start_in_drive = true\n");
    BOOST_CHECK(run.waitFor("IVPHELM_STATE", "DRIVE"));
  }
  {
    HelmRun run("", "Behavior = BHV_ConstantSpeed\n{\n  name = s\n  pwt = -1\n}\n");
    BOOST_CHECK(run.waitFor("IVPHELM_STATE", "MALCONFIG"));
    BOOST_CHECK(run.helm->output().find("MALCONFIG: ") != std::string::npos);
    run.mark();
    run.client->notify("MOOS_MANUAL_OVERRIDE", "false");
    BOOST_CHECK(run.waitFor("IVPHELM_STATE", "MALCONFIG"));
    BOOST_CHECK(run.helm->running());
  }
}

// Guide §5.7, the Kilo crash case: a standby helm takes over (DRIVE+) once the primary's
// heartbeat stops.
BOOST_AUTO_TEST_CASE(standby_helm_takes_over_from_a_crashed_primary) {
  HelmRun run("  start_in_drive = true\n", kBhv,
              "ProcessConfig = pHelmIvP_Standby\n{\n  AppTick = 10\n  CommsTick = 10\n"
              "  domain = course:0:359:360\n  domain = speed:0:4:21\n  standby = 1\n}\n");
  TestProcess standby("pHelmIvP", {run.moos_path, run.bhv_path, "--alias=pHelmIvP_Standby"});
  BOOST_REQUIRE(standby.waitForOutput("pHelmIvP is Running", 10));
  BOOST_CHECK(run.waitFor("IVPHELM_STATE", "STANDBY"));
  BOOST_CHECK(run.waitFor("IVPHELM_STATE", "DRIVE"));
  run.client->notify("DEPLOY", "true");
  BOOST_CHECK(run.waitFor("DESIRED_SPEED", 1.2));
  run.helm->stop(9);  // the primary crashes
  run.mark();
  BOOST_CHECK(run.waitFor("IVPHELM_STATE", "DRIVE+", 10));
  run.mark();
  BOOST_CHECK(run.waitFor("DESIRED_SPEED", 1.2));
  BOOST_CHECK(standby.running());
}

// The guide's Bravo mission file as is: the helm drives from scripted NAV_* mail exactly as
// its modes say (survey toward the first point, then home on RETURN).
BOOST_AUTO_TEST_CASE(bravo_fixture_drives_from_scripted_nav_mail) {
  const char* shared = std::getenv("MOOSIVP_SHARED");
  std::ifstream in(std::string(shared ? shared : "../shared") +
                   "/fixtures/missions/s2_bravo/bravo.bhv");
  std::stringstream bravo;
  bravo << in.rdbuf();
  HelmRun run("", bravo.str());
  run.client->notify("NAV_X", 0.0);
  run.client->notify("NAV_Y", -10.0);
  run.client->notify("NAV_HEADING", 180.0);
  run.client->notify("MOOS_MANUAL_OVERRIDE", "false");
  BOOST_CHECK(run.waitFor("MODE", "INACTIVE"));
  run.mark();
  run.client->notify("DEPLOY", "true");
  BOOST_CHECK(run.waitFor("MODE", "ACTIVE:SURVEYING"));
  BOOST_CHECK(run.waitFor("DESIRED_SPEED", 2.0));
  // Toward (60,-40) from (0,-10): bearing 116.57, the nearest course point is 117.
  BOOST_CHECK(run.waitFor("DESIRED_HEADING", 117.0));
  run.mark();
  run.client->notify("RETURN", "true");
  BOOST_CHECK(run.waitFor("MODE", "ACTIVE:RETURNING"));
  // Home is (0,0), due north of (0,-10).
  BOOST_CHECK(run.waitFor("DESIRED_HEADING", 0.0));
}
