// uLoadWatch (users guide ch. 51): every app's <APP>_ITER_GAP and <APP>_ITER_LEN (wildcard
// subscriptions) into LoadWatch (src/loadwatch); breaches post LOAD_WARNING, ULW_BREACH*,
// and a run warning; near breaches ULW_NEAR_BREACH*. The appcast is Listing 51.75's.
#pragma once

#include "AppCastingMOOSApp.h"
#include "LoadWatch.h"

class ULoadWatch : public AppCastingMOOSApp {
 public:
  ULoadWatch();

 protected:
  bool OnStartUp() override;
  bool OnConnectToServer() override;
  bool OnNewMail(MOOSMSG_LIST& mail) override;
  bool Iterate() override;
  bool buildReport() override;

 private:
  void registerVariables();
  void handle(const LoadEvent& e);

  LoadWatch m_watch;
  int m_breach_trigger = 1;
  bool m_counts_posted = false;
};
