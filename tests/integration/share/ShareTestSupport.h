// What pShare's integration tests and benchmark need around the programs: network namespaces
// (one with a multicast route on lo, or two joined by a veth pair: "different hosts"),
// MOOS communities (a MOOSDB, a pShare and a wire client, all inside a namespace if given),
// a pShareHub, and free ports.
//
//   NetNamespace ns("udpm");                    // moosivp-udpm-<pid>, lo up, 224/4 on lo
//   ShareCommunity a("alpha", "Output = X->localhost:9201\n", &ns);
//   a.client().notify("X", 1.0);
//
// Namespaces need root; NetNamespace::unavailable() says why not (empty when they work).
// Every namespace, link and process is removed by its destructor.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "MOOSDBProcess.h"
#include "TestProcess.h"
#include "WireTestClient.h"

namespace moos::test {

class NetNamespace {
 public:
  // Creates moosivp-<tag>-<pid> with lo up and multicast on. With `multicast_on_lo` the
  // namespace routes 224.0.0.0/4 to lo (one host); without, link() adds the route on eth0.
  // Throws std::runtime_error if an `ip` command fails.
  explicit NetNamespace(const std::string& tag, bool multicast_on_lo = true);
  ~NetNamespace();
  NetNamespace(const NetNamespace&) = delete;
  NetNamespace& operator=(const NetNamespace&) = delete;

  const std::string& name() const { return name_; }

  // Joins a and b with a veth pair, each end named eth0 with its /24 address (the addresses
  // exist only inside the namespaces), multicast routed over it.
  static void link(NetNamespace& a, const std::string& ip_a, NetNamespace& b,
                   const std::string& ip_b);

  // Why namespaces cannot be made here ("" when they can).
  static std::string unavailable();

  // Moves the calling thread into the namespace until destroyed: sockets opened and
  // processes started meanwhile belong to it.
  class Inside {
   public:
    explicit Inside(const NetNamespace* ns);  // nullptr: stays where it is
    ~Inside();
    Inside(const Inside&) = delete;
    Inside& operator=(const Inside&) = delete;

   private:
    int home_ = -1;
  };

 private:
  std::string name_;
};

// Runs a shell command; throws with its output if it fails.
void runCommand(const std::string& command);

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
