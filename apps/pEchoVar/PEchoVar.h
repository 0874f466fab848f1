// pEchoVar (users guide ch. 57): the echo/flip engine (EchoVar, src/echovar) on MOOS mail,
// its posts made with the type of the value echoed, and the appcast of Listing 57.5.
#pragma once

#include "AppCastingMOOSApp.h"
#include "EchoVar.h"

class PEchoVar : public AppCastingMOOSApp {
 public:
  PEchoVar();

 protected:
  bool OnStartUp() override;
  bool OnConnectToServer() override;
  bool OnNewMail(MOOSMSG_LIST& mail) override;
  bool Iterate() override;
  bool buildReport() override;

 private:
  void registerVariables();

  EchoVar m_engine;
  bool m_hold = true;
  bool m_latest_only = false;
};
