// pHostInfo (users guide ch. 55): finds this machine's IP address and posts it, with the
// MOOSDB port, the time warp and pShare's input routes, for the uField brokers.
#pragma once

#include <memory>
#include <string>

#include "AppCastingMOOSApp.h"
#include "HostInfoPublisher.h"

class PHostInfo : public AppCastingMOOSApp {
 public:
  PHostInfo();

 protected:
  bool OnStartUp() override;
  bool OnConnectToServer() override;
  bool OnNewMail(MOOSMSG_LIST& mail) override;
  bool Iterate() override;
  bool buildReport() override;

 private:
  void registerVariables();

  HostIPOptions m_options;
  std::string m_temp_file_dir = "~/";
  std::unique_ptr<HostInfoPublisher> m_publisher;
};
