// A pHelmIvP on its own MOOSDB and a wire client watching it, for the helm's end-to-end
// tests.
#pragma once

#include <algorithm>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "MOOSDBProcess.h"
#include "TestProcess.h"
#include "WireTestClient.h"

namespace helmtest {

using moos::test::MOOSDBProcess;
using moos::test::TestProcess;
using moos::test::WireTestClient;
using moos::test::writeTempFile;

inline const char* kBhv =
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

}  // namespace helmtest
