#include "ColregsSituation.h"

#include <cmath>

#include "AngleUtils.h"

std::string ColregsState::modeName() const {
  switch (mode) {
    case ColregsMode::None:
      return "none";
    case ColregsMode::Cpa:
      return "cpa";
    case ColregsMode::HeadOn:
      return "headon";
    case ColregsMode::GiveWay:
      return "giveway";
    case ColregsMode::StandOn:
      return "standon";
    case ColregsMode::Overtaking:
      return "overtaking";
    case ColregsMode::InExtremis:
      return "inextremis";
    case ColregsMode::Complete:
      return "complete";
  }
  return "none";
}

int ColregsState::modeId() const {
  switch (mode) {
    case ColregsMode::Cpa:
      return 50;
    case ColregsMode::HeadOn:
      return 60;
    case ColregsMode::GiveWay:
      return 70;
    case ColregsMode::StandOn:
      return 80;
    case ColregsMode::Overtaking:
      return 90;
    case ColregsMode::InExtremis:
      return 100;
    default:
      return 0;
  }
}

bool ColregsState::sticky() const {
  return mode == ColregsMode::HeadOn || mode == ColregsMode::GiveWay ||
         mode == ColregsMode::StandOn || mode == ColregsMode::Overtaking ||
         mode == ColregsMode::InExtremis;
}

ColregsState classifyEncounter(const ContactRelation& rel, const ColregsGeometry& g) {
  // b: the contact seen from ownship, a: ownship seen from the contact; both in (-180,180],
  // positive to starboard.
  const double b = angle180(rel.os_cn_rel_bng);
  const double a = angle180(rel.cn_os_rel_bng);
  const double fore_limit = 180 - g.abaft_beam;  // 67.5: well ahead of the beam
  ColregsState s;
  if (rel.roc <= 0) {
    s.mode = ColregsMode::Cpa;
    return s;
  }
  if (std::fabs(b) <= g.headon_bearing && std::fabs(a) <= g.headon_bearing) {
    s.mode = ColregsMode::HeadOn;  // both alter to starboard, pass port to port (rule 14)
  } else if (std::fabs(a) >= g.abaft_beam && std::fabs(b) < fore_limit) {
    s.mode = ColregsMode::Overtaking;  // ownship comes up from astern: keep clear (rule 13)
    s.submode = rel.os_port_of_cn ? "port" : "star";
  } else if (std::fabs(b) >= g.abaft_beam && std::fabs(a) < fore_limit) {
    s.mode = ColregsMode::StandOn;  // being overtaken: hold course and speed (rule 17)
    s.submode = "stern";
  } else if (b > 0 && b < g.abaft_beam && a < 0 && a > -g.abaft_beam) {
    s.mode = ColregsMode::GiveWay;  // the contact is on the starboard side (rule 15)
    s.submode = "stern";
  } else if (b < 0 && b > -g.abaft_beam && a > 0 && a < g.abaft_beam) {
    s.mode = ColregsMode::StandOn;  // ownship is on the contact's starboard side
    s.submode = "port";
  } else {
    // Each sees the other on the same side (already passing port to port, or starboard to
    // starboard): no rule applies, avoid by CPA.
    s.mode = ColregsMode::Cpa;
  }
  return s;
}

ColregsState nextColregsState(const ColregsState& now, const ContactRelation& rel, bool in_extremis,
                              const ColregsGeometry& g) {
  if (now.mode == ColregsMode::Complete) return now;
  if (now.sticky()) {
    if (rel.roc <= 0) return ColregsState{ColregsMode::Cpa, "none"};
    if (now.mode == ColregsMode::StandOn && in_extremis)
      return ColregsState{ColregsMode::InExtremis, "none"};
    return now;
  }
  ColregsState s = classifyEncounter(rel, g);
  if (s.mode == ColregsMode::StandOn && in_extremis)
    s = ColregsState{ColregsMode::InExtremis, "none"};
  return s;
}
