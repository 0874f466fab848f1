// uFldNodeComms (users guide ch. 95): in the shoreside, passes node reports and node
// messages between vehicles subject to range, groups, stealth/earange and rate limits. The
// rules are the NodeComms engine (src/ufield).
#pragma once

#include <memory>
#include <string>

#include "AppCastingMOOSApp.h"
#include "NodeComms.h"

class UFldNodeComms : public AppCastingMOOSApp {
 public:
  UFldNodeComms();

  const NodeComms& comms() const { return *m_comms; }

 protected:
  bool OnStartUp() override;
  bool OnConnectToServer() override;
  bool OnNewMail(MOOSMSG_LIST& mail) override;
  bool Iterate() override;
  bool buildReport() override;

 private:
  void registerVariables();

  NodeCommsConfig m_config;
  std::unique_ptr<NodeComms> m_comms;
};
