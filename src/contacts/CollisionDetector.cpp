#include "CollisionDetector.h"

#include <algorithm>
#include <cmath>

#include "ContactRecord.h"
#include "GeomUtils.h"
#include "MBUtils.h"
#include "RelativeMotion.h"

namespace {

bool inGroups(const std::vector<std::string>& groups, const std::string& group) {
  return std::any_of(groups.begin(), groups.end(),
                     [&](const std::string& g) { return MOOSStrCmp(g, group); });
}

// Node reports are a fraction of a second old and uneven; each vehicle is moved to `now`
// along its reported heading, but never by more than a few seconds.
constexpr double kMaxExtrapolation = 5;

}  // namespace

std::vector<std::string> CollisionDetector::enforceRangeOrder() {
  std::vector<std::string> warnings;
  CollisionDetectorSettings& s = m_settings;
  if (s.near_miss_range < s.collision_range) {
    warnings.push_back("near_miss_range " + doubleToStringX(s.near_miss_range) +
                       " is below collision_range; raised to " +
                       doubleToStringX(s.collision_range));
    s.near_miss_range = s.collision_range;
  }
  if (s.encounter_range < s.near_miss_range) {
    warnings.push_back("encounter_range " + doubleToStringX(s.encounter_range) +
                       " is below near_miss_range; raised to " +
                       doubleToStringX(s.near_miss_range));
    s.encounter_range = s.near_miss_range;
  }
  return warnings;
}

Postings CollisionDetector::startupPostings() const {
  const CollisionDetectorSettings& s = m_settings;
  return {Posting::text("COLLISION_DETECT_PARAMS",
                        "collision_range=" + doubleToStringX(s.collision_range) +
                            ",near_miss_range=" + doubleToStringX(s.near_miss_range) +
                            ",encounter_range=" + doubleToStringX(s.encounter_range)),
          Posting::number("ENCOUNTER_TOTAL", 0), Posting::number("NEAR_MISS_TOTAL", 0),
          Posting::number("COLLISION_TOTAL", 0)};
}

bool CollisionDetector::handleNodeReport(const std::string& report, double now) {
  const std::optional<ContactRecord> r =
      contactFromReport(report, CoordPolicy::LazyLatLon, m_geodesy);
  if (!r) return false;
  if (inGroups(m_settings.reject_groups, r->group)) return true;
  Vehicle& v = m_vehicles[r->name];
  v.state = r->motion();
  v.group = r->group;
  v.time = r->utc > 0 && r->utc <= now ? r->utc : now;
  return true;
}

bool CollisionDetector::ignored(const Vehicle& a, const Vehicle& b) const {
  return inGroups(m_settings.ignore_groups, a.group) && inGroups(m_settings.ignore_groups, b.group);
}

Postings CollisionDetector::iterate(double now, bool active) {
  Postings out;
  std::map<std::string, MotionState> at_now;
  for (const auto& [name, v] : m_vehicles)
    at_now[name] = advanced(v.state, std::clamp(now - v.time, 0.0, kMaxExtrapolation));
  double closest_now = -1;
  for (auto a = m_vehicles.begin(); a != m_vehicles.end(); ++a) {
    for (auto b = std::next(a); b != m_vehicles.end(); ++b) {
      if (ignored(a->second, b->second)) continue;
      const MotionState& pa = at_now[a->first];
      const MotionState& pb = at_now[b->first];
      const double rx = pb.x - pa.x, ry = pb.y - pa.y;
      const double range = std::hypot(rx, ry);
      if (closest_now < 0 || range < closest_now) closest_now = range;
      PairTrack& t = m_pairs[{a->first, b->first}];
      if (!t.have) {
        t = PairTrack{true, rx, ry, false, range, range};
        continue;
      }
      // The relative position moved on a straight line since the last iteration, so the
      // least range in between is the distance from the origin to that segment.
      const double between = distPointToSeg(t.rx, t.ry, rx, ry, 0, 0);
      t.rx = rx;
      t.ry = ry;
      if (!t.approaching) {
        t.farthest = std::max(t.farthest, range);
        if (range < t.farthest - kHysteresis) {
          t.approaching = true;
          t.closest = std::min(range, between);
        }
        continue;
      }
      t.closest = std::min({t.closest, between, range});
      if (range > t.closest + kHysteresis) {
        if (active) rate(now, a->first, b->first, t.closest, out);
        t.approaching = false;
        t.farthest = range;
      }
    }
  }
  if (closest_now >= 0 && (m_closest_ever < 0 || closest_now < m_closest_ever)) {
    m_closest_ever = closest_now;
    out.push_back(
        Posting::number("UCD_CLOSEST_RANGE_EVER", std::round(m_closest_ever * 100) / 100));
  }
  if (m_settings.post_closest_range && closest_now >= 0)
    out.push_back(Posting::number("UCD_CLOSEST_RANGE", std::round(closest_now * 100) / 100));
  return out;
}

void CollisionDetector::rate(double now, const std::string& a, const std::string& b, double cpa,
                             Postings& out) {
  const CollisionDetectorSettings& s = m_settings;
  if (cpa > s.encounter_range) return;
  Encounter e{now, a, b, std::round(cpa * 100) / 100, "encounter"};
  if (cpa <= s.collision_range)
    e.rank = "collision";
  else if (cpa <= s.near_miss_range)
    e.rank = "near_miss";
  m_encounters.push_back(e);
  for (EncounterCounts* c : {&m_totals, &m_per_vehicle[a], &m_per_vehicle[b]}) {
    ++c->encounters;
    if (e.rank == "collision") ++c->collisions;
    if (e.rank == "near_miss") ++c->near_misses;
  }
  postFlags(s.encounter_flags, e, out);
  if (e.rank == "near_miss") postFlags(s.near_miss_flags, e, out);
  if (e.rank == "collision") postFlags(s.collision_flags, e, out);
  if (s.report_all_encounters || e.rank != "encounter")
    out.push_back(Posting::text("UCD_REPORT", "cpa=" + doubleToStringX(e.cpa, 2) + ",vname1=" + a +
                                                  ",vname2=" + b + ",rank=" + e.rank));
  out.push_back(Posting::number("ENCOUNTER_TOTAL", m_totals.encounters));
  if (e.rank == "near_miss")
    out.push_back(Posting::number("NEAR_MISS_TOTAL", m_totals.near_misses));
  if (e.rank == "collision") out.push_back(Posting::number("COLLISION_TOTAL", m_totals.collisions));
  if (s.pulse_render) {
    const Vehicle& va = m_vehicles.at(a);
    const Vehicle& vb = m_vehicles.at(b);
    const double mx = (va.state.x + vb.state.x) / 2, my = (va.state.y + vb.state.y) / 2;
    const std::string color = e.rank == "collision"   ? "red"
                              : e.rank == "near_miss" ? "yellow"
                                                      : "white";
    out.push_back(Posting::text("VIEW_RANGE_PULSE",
                                "x=" + doubleToStringX(mx, 2) + ",y=" + doubleToStringX(my, 2) +
                                    ",radius=" + doubleToStringX(s.pulse_range) + ",duration=" +
                                    doubleToStringX(s.pulse_duration) + ",label=" + a + "_" + b +
                                    "_encounter,edge_color=" + color + ",fill_color=" + color +
                                    ",fill=0.4,time=" + doubleToStringX(now, 2)));
  }
}

void CollisionDetector::postFlags(const std::vector<MissionFlag>& flags, const Encounter& e,
                                  Postings& out) const {
  auto names = [&](std::string text) {
    text = findReplace(text, "$UP_V1", toupper(e.v1));
    text = findReplace(text, "$UP_V2", toupper(e.v2));
    text = findReplace(text, "$V1", e.v1);
    text = findReplace(text, "$V2", e.v2);
    return findReplace(text, "$IDX", uintToString(m_totals.encounters));
  };
  for (const MissionFlag& f : flags) {
    const std::string var = names(f.var);
    const std::string value = findReplace(names(f.value), "$CPA", doubleToStringX(e.cpa, 2));
    // $CPA or $IDX alone posts a number (guide 97.2.2).
    const bool lone = !f.quoted && (f.value == "$CPA" || f.value == "$IDX");
    if (lone)
      out.push_back(Posting::number(var, std::stod(value)));
    else
      out.push_back(Posting::text(var, value));
  }
}
