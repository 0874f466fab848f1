// uFldShoreBroker (users guide ch. 94): in the shoreside, answers vehicles' pings with
// NODE_BROKER_ACK and asks the local pShare to bridge the configured variables to each new
// vehicle. The handshake is the ShoreBroker engine (src/ufield).
#pragma once

#include <memory>
#include <set>
#include <string>
#include <vector>

#include "AppCastingMOOSApp.h"
#include "BridgeSpec.h"
#include "ShoreBroker.h"

class UFldShoreBroker : public AppCastingMOOSApp {
 public:
  UFldShoreBroker();

  const ShoreBroker& broker() const { return *m_broker; }

 protected:
  bool OnStartUp() override;
  bool OnConnectToServer() override;
  bool OnNewMail(MOOSMSG_LIST& mail) override;
  bool Iterate() override;
  bool buildReport() override;

 private:
  // One `bridge` or `qbridge` line, kept in file order.
  struct BridgeLine {
    bool quick = false;
    std::vector<BridgeSpec> bridges;
    std::vector<std::string> names;  // qbridge names
  };
  void registerVariables();
  void updateStaleWarnings();

  std::vector<BridgeLine> m_lines;
  std::vector<std::string> m_try_vnodes;
  std::string m_keyword;
  bool m_warning_on_stale = false;
  bool m_auto_bridge_appcast = true;
  bool m_auto_bridge_realmcast = true;
  bool m_auto_bridge_mhash = true;
  std::set<std::string> m_stale_warned;
  std::unique_ptr<ShoreBroker> m_broker;
};
