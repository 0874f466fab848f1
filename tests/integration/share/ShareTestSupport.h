// What pShare's integration tests and benchmark need around the programs (network namespaces
// are tests/support/NetNamespace.h): MOOS communities (a MOOSDB, a pShare and a wire client, all
// inside a namespace if given), a pShareHub, and free ports.
//
//   NetNamespace ns("udpm");                    // moosivp-udpm-<pid>, lo up, 224/4 on lo
//   ShareCommunity a("alpha", "Output = X->localhost:9201\n", &ns);
//   a.client().notify("X", 1.0);
//
// Every process is stopped by its destructor.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "MOOSDBProcess.h"
#include "NetNamespace.h"
#include "TestProcess.h"
#include "WireTestClient.h"

namespace moos::test {

// A UDP port nobody on this host (or namespace) is bound to right now.
int freeUdpPort();

// A MOOS community: MOOSDB on a free port, pShare configured with `pshare_block` (the lines
// inside ProcessConfig = pShare), and a wire client named uTester, all inside `ns` if given.
class ShareCommunity {
 public:
  ShareCommunity(const std::string& community, const std::string& pshare_block,
                 const NetNamespace* ns = nullptr,
                 const std::vector<std::string>& pshare_args = {});
  ~ShareCommunity();

  MOOSDBProcess& db() { return *db_; }
  TestProcess& pshare() { return *pshare_; }
  WireTestClient& client() { return *client_; }
  // Another wire client of this community's DB (made inside its namespace).
  std::unique_ptr<WireTestClient> newClient(const std::string& name);
  // Waits until pShare posts PSHARE_OUTPUT_SUMMARY and PSHARE_INPUT_SUMMARY containing
  // these texts: it is connected, subscribed and listening.
  bool waitReady(const std::string& output_part, const std::string& input_part, double timeout_s);
  const std::string& missionPath() const { return mission_path_; }

 private:
  const NetNamespace* ns_;
  std::unique_ptr<MOOSDBProcess> db_;
  std::string mission_path_;
  std::unique_ptr<TestProcess> pshare_;
  std::unique_ptr<WireTestClient> client_;
};

// pShareHub on a free loopback port.
class ShareHubProcess {
 public:
  ShareHubProcess();
  int port() const { return port_; }
  std::string transport() const { return "tcpq://127.0.0.1:" + std::to_string(port_); }
  TestProcess& process() { return *process_; }

 private:
  std::unique_ptr<TestProcess> process_;
  int port_ = 0;
};

}  // namespace moos::test
