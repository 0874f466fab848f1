// The COLREGS situation of an encounter (US Coast Guard rules 13-17; users guide ch. 39):
// head-on, crossing with the contact to starboard (ownship gives way) or to port (ownship
// stands on), overtaking, being overtaken, and plain CPA avoidance where the rules say
// nothing (the vessels already pass port to port, or the geometry is not a clear case).
// A mode entered while closing holds until the range opens.
#pragma once

#include <string>

#include "ContactRelation.h"

enum class ColregsMode { None, Cpa, HeadOn, GiveWay, StandOn, Overtaking, InExtremis, Complete };

struct ColregsState {
  ColregsMode mode = ColregsMode::None;
  std::string submode = "none";  // giveway: stern|bow; standon: port|stern; overtaking: port|star

  std::string modeName() const;  // "none", "cpa", "headon", "giveway", "standon", ...
  std::string fullName() const { return modeName() + ":" + submode; }
  int modeId() const;  // for $[MODE_ID] and COLREGS_AVOID_IX: none 0, cpa 50, ... complete 0
  bool sticky() const;
};

struct ColregsGeometry {
  double headon_bearing = 15;  // both see the other within this of dead ahead
  double abaft_beam = 112.5;   // 22.5 degrees abaft the beam: an overtaking aspect
};

// What a closing encounter is now, from ownship's and the contact's relative bearings.
ColregsState classifyEncounter(const ContactRelation& rel, const ColregsGeometry& g = {});

// The next state: a sticky mode holds while the range closes and is released to CPA
// avoidance once it opens; otherwise the encounter is classified afresh (CPA avoidance when
// opening). `in_extremis` (the stand-on vessel's CPA on its present leg too close) turns a
// stand-on into CPA avoidance for the rest of the encounter.
ColregsState nextColregsState(const ColregsState& now, const ContactRelation& rel, bool in_extremis,
                              const ColregsGeometry& g = {});
