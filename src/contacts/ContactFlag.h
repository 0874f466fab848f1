// A contact flag (users guide 15.3): a posting made at an event of the encounter, named by a
// trigger tag ahead of it: "@cpa SEND_MESSAGE = true", "@os_passes_cn_port X = 1", or a
// range crossing, "@<20 ROC = $[ROC]" (the range drops below 20 m), "@>39 ..." (rises
// above 39 m).
#pragma once

#include <optional>
#include <string>

#include "ContactRelation.h"
#include "MissionFlag.h"

struct ContactFlag {
  std::string tag;  // an EncounterEvents tag, or "<" / ">" with `range`
  double range = 0;
  MissionFlag flag;

  // nullopt for a missing or unknown tag or a bad flag.
  static std::optional<ContactFlag> parse(const std::string& text);
  // Whether the flag is due between two successive relations of the encounter.
  bool fires(const ContactRelation& before, const ContactRelation& now,
             const EncounterEvents& events) const;
};
