// The turns of BHV_FixedTurn (guide 44.3): each a turn_spec whose missing elements take the
// behavior's defaults (fix_turn, mod_hdg, turn_dir, speed, timeout) when the turn starts.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "VarDataPair.h"

struct TurnDefaults {
  double fix = 0;       // degrees to turn
  double mod_hdg = 20;  // degrees ahead of the current heading to ask for
  bool port = true;
  double speed = 1;
  double timeout = -1;  // seconds, -1 none
};

struct Turn {
  double fix = 0;
  double mod_hdg = 20;
  bool port = true;
  double speed = 1;
  double timeout = -1;
  std::vector<VarDataPair> flags;  // posted when the turn is done
};

class TurnSchedule {
 public:
  // "spd=2.5, mhdg=20, fix=360, turn=star, timeout=60, flag=STAGE=complete" (any subset,
  // flag repeatable); false with `why` on anything else.
  bool addSpec(const std::string& spec, std::string& why);
  void setRepeat(int repeat) { m_repeat = repeat; }

  // The next turn resolved against `defaults`, or nothing once the schedule (repeat+1
  // passes) is done. Without any turn_spec the schedule is one turn of the defaults.
  std::optional<Turn> next(const TurnDefaults& defaults);

 private:
  struct Spec {
    std::optional<double> fix, mod_hdg, speed, timeout;
    std::optional<bool> port;
    std::vector<VarDataPair> flags;
  };
  std::vector<Spec> m_specs;
  int m_repeat = 0;
  size_t m_index = 0;
  int m_pass = 0;
};
