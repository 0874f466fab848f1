// iSay (users guide ch. 64): SAY_MOOS requests (Utterance) go on the priority queue
// (UtterQueue); at most one is popped per iteration, when the pacing allows (UtterPacing),
// and its command (SpeechCommand) is started as a child process without waiting for it.
// SAY_FILTER = ignore pops without speaking, hold pops nothing. Without the speech program
// (espeak-ng unless speech_command names another) a configuration warning says so and
// utterances are popped but not spoken.
#pragma once

#include <sys/types.h>

#include <deque>
#include <string>

#include "AppCastingMOOSApp.h"
#include "SpeechCommand.h"
#include "UtterPacing.h"
#include "UtterQueue.h"

class ISay : public AppCastingMOOSApp {
 public:
  ISay();
  ~ISay() override;

 protected:
  bool OnStartUp() override;
  bool OnConnectToServer() override;
  bool OnNewMail(MOOSMSG_LIST& mail) override;
  bool Iterate() override;
  bool buildReport() override;

 private:
  void registerVariables();
  void request(const CMOOSMsg& msg);
  void reapChild();
  void utter(Utterance u);
  bool spawn(const std::vector<std::string>& argv);

  SpeechSettings m_settings;
  double m_min_interval = 1;
  IntervalPolicy m_policy = IntervalPolicy::FromEnd;
  std::string m_volume = "normal";

  UtterQueue m_queue;
  UtterPacing m_pacing;
  std::string m_filter = "none";
  bool m_speech_found = false;
  unsigned m_unhandled_audios = 0;
  pid_t m_child = -1;
  std::deque<std::pair<Utterance, double>> m_done;  // processed, newest first, with post time
};
