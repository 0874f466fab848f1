// pXRelay (users guide 4.8): subscribes to INCOMING_VAR; on each iteration after mail came
// it posts OUTGOING_VAR = its post count. Every iteration it also posts the iterate and
// post rates, <OUTGOING_VAR>_ITER_HZ and <OUTGOING_VAR>_POST_HZ (MOOS time). A plain
// CMOOSApp, as the guide's example of OnStartUp / OnNewMail / Iterate.
#pragma once

#include <string>

#include "CMOOSApp.h"
#include "RateMeter.h"
#include "Relay.h"

class PXRelay : public CMOOSApp {
 public:
  PXRelay();

 protected:
  bool OnStartUp() override;
  bool OnConnectToServer() override;
  bool OnNewMail(MOOSMSG_LIST& mail) override;
  bool Iterate() override;

 private:
  std::string m_incoming_var;
  std::string m_outgoing_var;
  Relay m_relay;
  RateMeter m_iterations;
  RateMeter m_posts;
};
