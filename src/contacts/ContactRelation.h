// Where a contact stands relative to ownship and ownship relative to the contact (users
// guide 15.3): the values of the contact-flag macros, and the events of an encounter (the
// contact-flag trigger tags) found by comparing two successive relations.
#pragma once

#include <string>

#include "MotionState.h"

struct ContactRelation {
  double range = 0;
  double roc = 0;               // rate of closure, m/s (positive while closing)
  double bng_rate = 0;          // of the contact's bearing from ownship, deg/s
  double os_cn_rel_bng = 0;     // the contact's bearing relative to ownship's heading
  double cn_os_rel_bng = 0;     // ownship's bearing relative to the contact's heading
  double cn_spd_in_os_pos = 0;  // the contact's speed towards ownship
  bool os_fore_of_cn = false, os_aft_of_cn = false, os_port_of_cn = false, os_star_of_cn = false;
  bool cn_fore_of_os = false, cn_aft_of_os = false, cn_port_of_os = false, cn_star_of_os = false;

  static ContactRelation between(const MotionState& ownship, const MotionState& contact);
};

// What happened between two successive relations of one encounter.
struct EncounterEvents {
  bool cpa = false;  // the range stopped closing
  bool os_passes_cn = false, os_passes_cn_port = false, os_passes_cn_star = false;
  bool cn_passes_os = false, cn_passes_os_port = false, cn_passes_os_star = false;
  bool os_crosses_cn = false, os_crosses_cn_bow = false, os_crosses_cn_stern = false;
  bool cn_crosses_os = false, cn_crosses_os_bow = false, cn_crosses_os_stern = false;

  // The flag of a trigger tag's name without its '@' ("cpa", "os_passes_cn_port", ...);
  // false for an unknown tag.
  bool has(const std::string& tag) const;
  static bool knownTag(const std::string& tag);
};
EncounterEvents encounterEvents(const ContactRelation& before, const ContactRelation& now);
