// uFldMessageHandler (users guide ch. 96): on a vehicle, unpacks incoming NODE_MESSAGEs
// addressed to it into posts of their variable and value. The rules are the MessageHandler
// engine (src/ufield).
#pragma once

#include <memory>
#include <vector>

#include "AppCastingMOOSApp.h"
#include "MessageHandler.h"

class UFldMessageHandler : public AppCastingMOOSApp {
 public:
  UFldMessageHandler();

  const MessageHandler& handler() const { return *m_handler; }

 protected:
  bool OnStartUp() override;
  bool OnConnectToServer() override;
  bool OnNewMail(MOOSMSG_LIST& mail) override;
  bool Iterate() override;
  bool buildReport() override;

 private:
  MessageHandlerConfig m_config;
  int m_appcast_trunc_msg = 75;
  std::unique_ptr<MessageHandler> m_handler;
};
