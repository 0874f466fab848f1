// uFldNodeBroker (users guide ch. 93): on a vehicle, pings candidate shoreside communities
// through pShare and, once one acknowledges, asks pShare to bridge the configured variables
// to it. The handshake is the NodeBroker engine (src/ufield).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "AppCastingMOOSApp.h"
#include "BridgeSpec.h"
#include "NodeBroker.h"

class UFldNodeBroker : public AppCastingMOOSApp {
 public:
  UFldNodeBroker();

  const NodeBroker& broker() const { return *m_broker; }

 protected:
  bool OnStartUp() override;
  bool OnConnectToServer() override;
  bool OnNewMail(MOOSMSG_LIST& mail) override;
  bool Iterate() override;
  bool buildReport() override;

 private:
  void registerVariables();

  std::vector<std::string> m_try_hosts;
  std::vector<BridgeSpec> m_bridge_lines;  // in file order
  std::string m_keyword;
  bool m_auto_bridge_appcast = true;
  bool m_auto_bridge_realmcast = true;
  std::unique_ptr<NodeBroker> m_broker;
};
