// uTimerScript (guide ch. 48): posts a configured script of events to the MOOSDB over time.
// The script itself (clock, resets, macros) is the timerscript library; this class parses
// the block, feeds the script the cue variables and the logic-condition verdict, makes its
// posts, and quits after its own EXITED_NORMALLY comes back.
#pragma once

#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "AppCastingMOOSApp.h"
#include "LogicCondition.h"
#include "LogicVariables.h"
#include "TimerScript.h"

class UTimerScript : public AppCastingMOOSApp {
 public:
  UTimerScript();

  const TimerScript* script() const { return m_script.get(); }

 protected:
  bool OnStartUp() override;
  bool OnConnectToServer() override;
  bool OnNewMail(MOOSMSG_LIST& mail) override;
  bool Iterate() override;
  bool buildReport() override;

 private:
  void registerVariables();
  void handleMail(const CMOOSMsg& msg);
  bool blocked() const;
  bool conditionsOk() const;
  void makePost(const ScriptPost& post);

  TimerScriptConfig m_config;
  std::vector<LogicCondition> m_conditions;
  std::string m_pause_var = "UTS_PAUSE";
  std::string m_reset_var = "UTS_RESET";
  std::string m_forward_var = "UTS_FORWARD";
  std::string m_status_var = "UTS_STATUS";
  std::vector<std::string> m_block_on;
  bool m_time_zero_db = false;  // time_zero = db_start
  bool m_verbose = true;

  std::unique_ptr<TimerScript> m_script;
  LogicValueMap m_values;  // latest values of the condition variables
  std::vector<std::string> m_db_clients;
  bool m_db_start_known = false;
  bool m_zero_applied = false;
  bool m_quitting = false;
  std::deque<ScriptPost> m_recent;  // for the appcast table, newest last
};
