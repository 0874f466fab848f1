#include "ContactRelation.h"

#include <string>

#include "RelativeMotion.h"

namespace {

// Relative bearings split into ahead of / abaft the beam and to port / to starboard.
bool fore(double rel_bng) { return rel_bng < 90 || rel_bng > 270; }
bool starboard(double rel_bng) { return rel_bng > 0 && rel_bng < 180; }
bool port(double rel_bng) { return rel_bng > 180; }

}  // namespace

ContactRelation ContactRelation::between(const MotionState& os, const MotionState& cn) {
  ContactRelation r;
  r.range = rangeBetween(os, cn);
  r.roc = -rangeRate(os, cn);
  r.bng_rate = bearingRate(os, cn);
  r.os_cn_rel_bng = relativeBearing(os, cn.x, cn.y);
  r.cn_os_rel_bng = relativeBearing(cn, os.x, os.y);
  r.cn_spd_in_os_pos = speedTowards(cn, os.x, os.y);
  r.os_fore_of_cn = fore(r.cn_os_rel_bng);
  r.os_aft_of_cn = !r.os_fore_of_cn;
  r.os_star_of_cn = starboard(r.cn_os_rel_bng);
  r.os_port_of_cn = port(r.cn_os_rel_bng);
  r.cn_fore_of_os = fore(r.os_cn_rel_bng);
  r.cn_aft_of_os = !r.cn_fore_of_os;
  r.cn_star_of_os = starboard(r.os_cn_rel_bng);
  r.cn_port_of_os = port(r.os_cn_rel_bng);
  return r;
}

EncounterEvents encounterEvents(const ContactRelation& a, const ContactRelation& b) {
  EncounterEvents e;
  e.cpa = a.roc > 0 && b.roc <= 0;
  // Passing a beam: from ahead of it to abaft it or back; crossing: from one side of the
  // centre line to the other.
  e.os_passes_cn = a.os_fore_of_cn != b.os_fore_of_cn;
  e.os_passes_cn_port = e.os_passes_cn && b.os_port_of_cn;
  e.os_passes_cn_star = e.os_passes_cn && b.os_star_of_cn;
  e.cn_passes_os = a.cn_fore_of_os != b.cn_fore_of_os;
  e.cn_passes_os_port = e.cn_passes_os && b.cn_port_of_os;
  e.cn_passes_os_star = e.cn_passes_os && b.cn_star_of_os;
  e.os_crosses_cn = (a.os_port_of_cn && b.os_star_of_cn) || (a.os_star_of_cn && b.os_port_of_cn);
  e.os_crosses_cn_bow = e.os_crosses_cn && b.os_fore_of_cn;
  e.os_crosses_cn_stern = e.os_crosses_cn && b.os_aft_of_cn;
  e.cn_crosses_os = (a.cn_port_of_os && b.cn_star_of_os) || (a.cn_star_of_os && b.cn_port_of_os);
  e.cn_crosses_os_bow = e.cn_crosses_os && b.cn_fore_of_os;
  e.cn_crosses_os_stern = e.cn_crosses_os && b.cn_aft_of_os;
  return e;
}

namespace {

const bool* eventFlag(const EncounterEvents& e, const std::string& tag) {
  if (tag == "cpa") return &e.cpa;
  if (tag == "os_passes_cn") return &e.os_passes_cn;
  if (tag == "os_passes_cn_port") return &e.os_passes_cn_port;
  if (tag == "os_passes_cn_star") return &e.os_passes_cn_star;
  if (tag == "cn_passes_os") return &e.cn_passes_os;
  if (tag == "cn_passes_os_port") return &e.cn_passes_os_port;
  if (tag == "cn_passes_os_star") return &e.cn_passes_os_star;
  if (tag == "os_crosses_cn") return &e.os_crosses_cn;
  if (tag == "os_crosses_cn_bow") return &e.os_crosses_cn_bow;
  if (tag == "os_crosses_cn_stern") return &e.os_crosses_cn_stern;
  if (tag == "cn_crosses_os") return &e.cn_crosses_os;
  if (tag == "cn_crosses_os_bow") return &e.cn_crosses_os_bow;
  if (tag == "cn_crosses_os_stern") return &e.cn_crosses_os_stern;
  return nullptr;
}

}  // namespace

bool EncounterEvents::has(const std::string& tag) const {
  const bool* flag = eventFlag(*this, tag);
  return flag && *flag;
}

bool EncounterEvents::knownTag(const std::string& tag) {
  return eventFlag(EncounterEvents{}, tag) != nullptr;
}
