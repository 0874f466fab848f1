#include "NodeReporter.h"

#include <cmath>

#include "AngleUtils.h"
#include "GeomUtils.h"
#include "MBUtils.h"

std::optional<CrossFillPolicy> parseCrossFillPolicy(const std::string& s) {
  const std::string v = tolower(stripBlankEnds(s));
  if (v == "literal") return CrossFillPolicy::Literal;
  if (v == "fill-empty") return CrossFillPolicy::FillEmpty;
  if (v == "global") return CrossFillPolicy::Global;
  if (v == "fill-latest" || v == "use-latest") return CrossFillPolicy::FillLatest;
  return std::nullopt;
}

double defaultPlatformLength(const std::string& type) {
  const std::string t = tolower(type);
  if (t == "kayak" || t == "mokai" || t == "uuv" || t == "auv") return 4;
  if (t == "ship") return 18;
  if (t == "glider") return 3;
  return 0;
}

NodeReporter::NodeReporter(NodeReporterConfig cfg) : m_cfg(std::move(cfg)) {}

bool NodeReporter::onNav(const std::string& suffix, double value, double now) {
  static const char* known[] = {"X", "Y", "LAT", "LONG", "SPEED", "HEADING", "DEPTH", "YAW"};
  const std::string s = toupper(suffix);
  for (const char* k : known)
    if (s == k) {
      if (!std::isfinite(value)) return false;
      m_nav[s] = {value, now};
      return true;
    }
  return false;
}

void NodeReporter::onHelmState(const std::string& state, double now) {
  m_helm_state = toupper(stripBlankEnds(state));
  m_helm_time = now;
}

void NodeReporter::onHelmSummary(const std::string& summary) {
  for (const std::string& raw : parseString(summary, ',')) {
    std::string rest = stripBlankEnds(raw);
    // A helm without mode declarations writes "modes=none": the report then says DRIVE.
    if (tolower(biteStringX(rest, '=')) == "modes") m_helm_modes = rest == "none" ? "" : rest;
  }
}

bool NodeReporter::addAspect(const std::string& spec) {
  std::string rest = stripBlankEnds(spec);
  const std::string key = biteStringX(rest, '=');
  if (key.empty() || rest.empty() || strContainsWhite(key)) return false;
  for (auto& [k, v] : m_aspects)
    if (k == key) {
      v = rest;
      return true;
    }
  m_aspects.emplace_back(key, rest);
  return true;
}

bool NodeReporter::addRider(const std::string& spec, std::string& why) {
  auto r = NodeRider::fromSpec(spec, why);
  if (!r) return false;
  m_riders.push_back(*r);
  return true;
}

bool NodeReporter::onRiderMail(const std::string& var, double value) {
  bool any = false;
  for (NodeRider& r : m_riders)
    if (r.var() == var) {
      r.setValue(value);
      any = true;
    }
  return any;
}

bool NodeReporter::onRiderMail(const std::string& var, const std::string& value) {
  bool any = false;
  for (NodeRider& r : m_riders)
    if (r.var() == var) {
      r.setValue(value);
      any = true;
    }
  return any;
}

std::string NodeReporter::helmMode(double now) const {
  if (m_helm_time < 0) return "NOHELM-EVER";
  const double gap = now - m_helm_time;
  if (gap > m_cfg.nohelm_threshold) return "NOHELM-" + intToString(static_cast<long long>(gap));
  if (m_helm_state == "PARK") return "DISENGAGED";
  if (strBegins(m_helm_state, "DRIVE")) return m_helm_modes.empty() ? "DRIVE" : m_helm_modes;
  return m_helm_state;
}

void NodeReporter::resolvePositions(std::optional<double>& x, std::optional<double>& y,
                                    std::optional<double>& lat, std::optional<double>& lon) const {
  auto get = [this](const char* k) -> const Timed* {
    auto it = m_nav.find(k);
    return (it == m_nav.end()) ? nullptr : &it->second;
  };
  const Timed* tx = get("X");
  const Timed* ty = get("Y");
  const Timed* tlat = get("LAT");
  const Timed* tlon = get("LONG");
  const bool have_xy = tx && ty;
  const bool have_ll = tlat && tlon;
  if (have_xy) {
    x = tx->value;
    y = ty->value;
  }
  if (have_ll) {
    lat = tlat->value;
    lon = tlon->value;
  }
  if (!m_geo.IsInitialised()) return;
  auto xyFromLL = [&]() {
    double n = 0, e = 0;
    if (m_geo.LatLong2LocalUTM(*lat, *lon, n, e)) {
      x = e;
      y = n;
    }
  };
  auto llFromXY = [&]() {
    double la = 0, lo = 0;
    if (m_geo.UTM2LatLong(*x, *y, la, lo)) {
      lat = la;
      lon = lo;
    }
  };
  switch (m_cfg.crossfill) {
    case CrossFillPolicy::Literal:
      break;
    case CrossFillPolicy::FillEmpty:
      if (have_ll && !have_xy) xyFromLL();
      if (have_xy && !have_ll) llFromXY();
      break;
    case CrossFillPolicy::Global:
      if (have_ll) xyFromLL();
      break;
    case CrossFillPolicy::FillLatest: {
      const double t_xy = have_xy ? std::min(tx->time, ty->time) : -1;
      const double t_ll = have_ll ? std::min(tlat->time, tlon->time) : -1;
      if (have_ll && t_ll > t_xy)
        xyFromLL();
      else if (have_xy && t_xy > t_ll)
        llFromXY();
      break;
    }
  }
}

NodeRecord NodeReporter::build(double now) {
  NodeRecord r;
  r.name = m_cfg.name;
  resolvePositions(r.x, r.y, r.lat, r.lon);
  if (m_cfg.coord_policy_global) {
    r.x.reset();
    r.y.reset();
  }
  auto nav = [this](const char* k) -> std::optional<double> {
    auto it = m_nav.find(k);
    if (it == m_nav.end()) return std::nullopt;
    return it->second.value;
  };
  r.speed = nav("SPEED");
  if (auto h = nav("HEADING")) r.heading = angle360(*h);
  r.depth = nav("DEPTH");
  r.yaw = nav("YAW");
  r.type = m_cfg.platform_type;
  r.color = m_cfg.platform_color;
  r.group = m_cfg.group;
  r.mode = helmMode(now);
  r.allstop = m_allstop;
  r.load_warning = m_load_warning;
  r.time = now;
  const double len = (m_cfg.platform_length > 0) ? m_cfg.platform_length
                                                 : defaultPlatformLength(m_cfg.platform_type);
  r.length = len;
  if (m_cfg.platform_beam > 0) r.beam = m_cfg.platform_beam;
  r.extras = m_aspects;
  for (NodeRider& rider : m_riders)
    if (rider.include(now)) r.extras.emplace_back(rider.field(), rider.value());
  return r;
}

bool NodeReporter::due(double now, const NodeRecord& rec) {
  if (!m_last_report) return true;
  const double gap = now - m_last_report_time;
  if (m_cfg.blackout_interval > 0 && gap < m_blackout_current) return false;
  if (!m_cfg.extrap_enabled) return true;
  if (gap > m_cfg.extrap_max_gap) return true;
  const NodeRecord& last = *m_last_report;
  if (rec.heading && last.heading &&
      angleDiff(*rec.heading, *last.heading) > m_cfg.extrap_hdg_thresh)
    return true;
  if (rec.x && rec.y && last.x && last.y) {
    // Where the last report says we would be now, sailing on at its heading and speed.
    double ex = *last.x;
    double ey = *last.y;
    projectPoint(last.heading.value_or(0), last.speed.value_or(0) * gap, *last.x, *last.y, ex, ey);
    if (distPointToPoint(ex, ey, *rec.x, *rec.y) > m_cfg.extrap_pos_thresh) return true;
  }
  return false;
}

std::optional<NodeRecord> NodeReporter::makeReport(double now) {
  if (m_nav.empty()) return std::nullopt;
  // build() marks riders as included; a report held back must not count for them.
  std::vector<NodeRider> saved = m_riders;
  NodeRecord draft = build(now);
  if (!due(now, draft)) {
    m_riders = saved;
    return std::nullopt;
  }
  draft.index = m_index++;
  m_last_report = draft;
  m_last_report_time = now;
  m_blackout_current = m_cfg.blackout_interval;
  if (m_cfg.blackout_variance > 0) {
    std::uniform_real_distribution<double> spread(-m_cfg.blackout_variance,
                                                  m_cfg.blackout_variance);
    m_blackout_current = std::max(0.0, m_cfg.blackout_interval + spread(m_rng));
  }
  return draft;
}
