// pDeadManPost (users guide ch. 59): any mail on heartbeat_var is a heartbeat; when none
// has come for max_noheart seconds (MOOS time) the deadflags are posted, as the post
// policy says (DeadManTimer, src/deadman). The appcast is Listing 59.2's.
#pragma once

#include <string>
#include <vector>

#include "AppCastingMOOSApp.h"
#include "DeadManTimer.h"
#include "MissionFlag.h"

class PDeadManPost : public AppCastingMOOSApp {
 public:
  PDeadManPost();

 protected:
  bool OnStartUp() override;
  bool OnConnectToServer() override;
  bool OnNewMail(MOOSMSG_LIST& mail) override;
  bool Iterate() override;
  bool buildReport() override;

 private:
  void registerVariables();
  void postDeadFlags();

  std::string m_heartbeat_var;
  bool m_active_at_start = true;
  double m_max_noheart = 10;
  PostPolicy m_policy = PostPolicy::Once;
  std::vector<MissionFlag> m_deadflags;

  DeadManTimer m_timer;
};
