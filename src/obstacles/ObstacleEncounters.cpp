#include "ObstacleEncounters.h"

#include "MBUtils.h"
#include "NodeRecord.h"
#include "ObstacleSpec.h"

ObstacleEncounters::ObstacleEncounters(ObstacleEncounterSettings settings)
    : m_settings(std::move(settings)) {}

bool ObstacleEncounters::handleKnownObstacle(const std::string& text, double now) {
  const auto spec = parseObstacleSpec(text);
  if (!spec || spec->label().empty()) return false;
  Known& k = m_obstacles[spec->label()];
  k.poly = spec->poly;
  k.expires = spec->duration >= 0 ? now + spec->duration : -1;
  return true;
}

bool ObstacleEncounters::handleNodeReport(const std::string& report) {
  const auto r = stringToNodeRecord(report);
  if (!r || r->name.empty() || !r->x || !r->y) return false;
  m_vehicles[tolower(r->name)] = {*r->x, *r->y};
  return true;
}

std::vector<std::pair<std::string, double>> ObstacleEncounters::currentEncounters() const {
  std::vector<std::pair<std::string, double>> out;
  for (const auto& [key, t] : m_tracks)
    if (t.in_encounter) out.emplace_back(key.first + "/" + key.second, t.now);
  return out;
}

Postings ObstacleEncounters::iterate(double now) {
  Postings out;
  // An obstacle that expires ends its encounters where they stand.
  for (auto it = m_obstacles.begin(); it != m_obstacles.end();) {
    if (it->second.expires < 0 || now <= it->second.expires) {
      ++it;
      continue;
    }
    for (auto& [key, t] : m_tracks)
      if (key.second == it->first && t.in_encounter) {
        t.in_encounter = false;
        rate(now, key.first, key.second, t.least, out);
      }
    it = m_obstacles.erase(it);
  }
  double least_now = -1;
  for (const auto& [vname, pos] : m_vehicles) {
    for (const auto& [label, k] : m_obstacles) {
      const double d = k.poly.dist_to_poly(pos.first, pos.second);
      if (least_now < 0 || d < least_now) least_now = d;
      Track& t = m_tracks[{vname, label}];
      t.now = d;
      if (d < m_settings.encounter_dist) {
        t.least = t.in_encounter ? std::min(t.least, d) : d;
        t.in_encounter = true;
      } else if (t.in_encounter) {
        t.in_encounter = false;
        rate(now, vname, label, t.least, out);
      }
    }
  }
  if (least_now >= 0 && (m_global_min < 0 || least_now < m_global_min)) {
    m_global_min = least_now;
    out.push_back(Posting::number("OB_GLOBAL_MIN", least_now));
  }
  return out;
}

void ObstacleEncounters::rate(double now, const std::string& vname, const std::string& ob,
                              double dist, Postings& out) {
  ObstacleEncounter e{now, vname, ob, dist, "encounter"};
  ++m_enc;
  if (dist < m_settings.collision_dist) {
    e.rank = "collision";
    ++m_coll;
    postFlags(m_settings.collision_flags, e, out);
  } else if (dist < m_settings.near_miss_dist) {
    e.rank = "near_miss";
    ++m_miss;
    postFlags(m_settings.near_miss_flags, e, out);
  }
  postFlags(m_settings.encounter_flags, e, out);
  m_history.push_back(e);
}

void ObstacleEncounters::postFlags(const std::vector<MissionFlag>& flags,
                                   const ObstacleEncounter& e, Postings& out) const {
  const std::vector<std::pair<std::string, std::string>> macros = {
      {"$DIST", doubleToString(e.dist, 2)},
      {"$VNAME", e.vname},
      {"$ID", e.obstacle},
      {"$ENC_CNT", uintToString(m_enc)},
      {"$MISS_CNT", uintToString(m_miss)},
      {"$COLL_CNT", uintToString(m_coll)}};
  // The original posts a kind's flags last-configured first (its Bo-Alpha log).
  for (auto f = flags.rbegin(); f != flags.rend(); ++f) {
    std::string var = f->var, value = f->value;
    for (const auto& [macro, text] : macros) {
      var = findReplace(var, macro, text);
      value = findReplace(value, macro, text);
    }
    // A lone number macro posts a number ($DIST at full precision).
    if (!f->quoted && f->value == "$DIST")
      out.push_back(Posting::number(var, e.dist));
    else if (!f->quoted && isNumber(value))
      out.push_back(Posting::number(var, std::stod(value)));
    else
      out.push_back(Posting::text(var, value));
  }
}
