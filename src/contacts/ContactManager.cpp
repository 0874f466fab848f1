#include "ContactManager.h"

#include <algorithm>
#include <cmath>

#include "CPAEngine.h"
#include "DecayWindow.h"
#include "MBUtils.h"
#include "MacroExpander.h"
#include "RelativeMotion.h"

namespace {

std::string fmt(double v, int precision = 2) { return doubleToStringX(v, precision); }

// A flag's posting once its value is expanded: a number goes out as a double.
Posting flagPosting(const MissionFlag& flag, const std::string& value) {
  if (auto number = flag.numberValue(value)) return Posting::number(flag.var, *number);
  return Posting::text(flag.var, value);
}

}  // namespace

ContactManager::ContactManager(std::string ownship) : m_ownship(std::move(ownship)) {}

// ---------------------------------------------------------------- configuration and mail

bool ContactManager::applyAlert(const std::string& line, const std::string& source,
                                std::string& error) {
  const std::optional<AlertLine> parsed = parseAlertLine(line, error);
  if (!parsed) return false;
  auto it = std::find_if(m_alerts.begin(), m_alerts.end(),
                         [&](const ContactAlert& a) { return a.id == parsed->id; });
  if (it == m_alerts.end()) {
    m_alerts.emplace_back();
    it = std::prev(m_alerts.end());
    it->source = source;
  } else if (source != "mission file") {
    it->source = source;
  }
  ++it->requests;
  const bool ok = applyAlertLine(*it, *parsed, error);
  fillDefaultRanges(*it);
  return ok;
}

void ContactManager::setDefaultRanges(double alert_range, double cpa_range) {
  m_default_alert_range = alert_range;
  m_default_cpa_range = cpa_range;
  for (ContactAlert& a : m_alerts) fillDefaultRanges(a);
}

void ContactManager::fillDefaultRanges(ContactAlert& alert) const {
  if (alert.alert_range < 0 && m_default_alert_range >= 0)
    alert.alert_range = m_default_alert_range;
  if (alert.cpa_range < 0 && m_default_cpa_range >= 0) alert.cpa_range = m_default_cpa_range;
}

bool ContactManager::addAlertConfig(const std::string& line, std::string& error) {
  return applyAlert(removeWhite(line), "mission file", error);
}

bool ContactManager::handleAlertRequest(const std::string& request, const std::string& source,
                                        std::string& error) {
  ++m_alert_requests;
  return applyAlert(request, source, error);
}

bool ContactManager::handleReportRequest(const std::string& request, double now,
                                         std::string& error) {
  std::optional<RangeReport> report = RangeReport::parse(request, error);
  if (!report) return false;
  report->expires = now + m_settings.range_report_timeout;
  auto it = m_reports.find(report->var);
  if (it != m_reports.end()) {
    // A renewed request keeps what was posted, so an unchanged list is not posted again.
    report->last_posted = it->second.last_posted;
    report->posted = it->second.posted;
    it->second = *report;
    return true;
  }
  if (m_reports.size() >= m_settings.range_report_maxsize) {
    error = "too many range reports (range_report_maxsize " +
            uintToString(m_settings.range_report_maxsize) + "): " + request;
    return false;
  }
  m_reports.emplace(report->var, *report);
  return true;
}

void ContactManager::handleDisplayRadii(const std::string& value) {
  const std::string v = tolower(stripBlankEnds(value));
  if (v == "true" || v == "on") {
    m_display_request = true;
  } else if (v == "false" || v == "off") {
    m_display_request = false;
  } else if (v == "toggle") {
    m_display_request = !m_display_radii;
  } else if (!v.empty()) {
    m_display_id = stripBlankEnds(value);
    m_display_request = true;
  }
  if (m_display_request) m_display_radii = *m_display_request;
}

void ContactManager::handleDisable(const std::string& value) { handleAble(value, true); }

void ContactManager::handleEnable(const std::string& value) { handleAble(value, false); }

void ContactManager::handleAble(const std::string& value, bool disable) {
  const std::string v = stripBlankEnds(value);
  if (v.empty()) return;
  // Anything but a bare contact id is already in the helm's form and passes through.
  if (v.find('=') != std::string::npos) {
    m_pending.push_back(Posting::text("BHV_ABLE_FILTER", v));
    return;
  }
  m_pending.push_back(
      Posting::text("BHV_ABLE_FILTER",
                    std::string("action=") + (disable ? "disable" : "enable") + ", contact=" + v));
  const bool listed = std::find(m_disabled.begin(), m_disabled.end(), v) != m_disabled.end();
  if (disable) {
    if (!listed) m_disabled.push_back(v);
    m_recent_disable = v;
  } else {
    m_disabled.erase(std::remove(m_disabled.begin(), m_disabled.end(), v), m_disabled.end());
    m_recent_enable = v;
  }
  postAbleFlags(disable ? m_settings.disable_flags : m_settings.enable_flags, m_pending);
  postAbleFlags(m_settings.able_flags, m_pending);
}

void ContactManager::postAbleFlags(const std::vector<MissionFlag>& flags, Postings& out) {
  std::string all;
  for (const auto& d : m_disabled) all += (all.empty() ? "" : ",") + d;
  const auto lookup = [&](const std::string& name) -> std::optional<std::string> {
    if (name == "RECENT_DISABLE") return m_recent_disable;
    if (name == "RECENT_ENABLE") return m_recent_enable;
    if (name == "TOTAL_DISABLED") return uintToString(m_disabled.size());
    if (name == "ALL_DISABLED") return all.empty() ? std::string("none") : all;
    return std::nullopt;
  };
  for (const auto& flag : flags) out.push_back(flagPosting(flag, expandMacros(flag.value, lookup)));
}

bool ContactManager::handleNodeReport(const std::string& report, double now) {
  std::optional<ContactRecord> record =
      contactFromReport(report, m_settings.coord_policy, m_geodesy);
  if (!record) return false;
  if (MOOSStrCmp(record->name, m_ownship)) return true;
  const ContactManagerSettings& s = m_settings;
  // The global filter rejects a contact on arrival (its region is judged each iteration).
  if (!s.filter.namePasses(record->name) || !s.filter.typePasses(record->type) ||
      !s.filter.groupPasses(record->group))
    return true;
  auto it = m_contacts.find(record->name);
  if (it == m_contacts.end()) {
    if (s.reject_range >= 0 && std::hypot(record->x - m_os.x, record->y - m_os.y) > s.reject_range)
      return true;
    it = m_contacts.emplace(record->name, ManagedContact{}).first;
    m_new_contacts.push_back(record->name);
  }
  it->second.record = *record;
  it->second.received = now;
  return true;
}

void ContactManager::handleNav(const std::string& var, double value) {
  if (var == "NAV_X") m_os.x = value;
  if (var == "NAV_Y") m_os.y = value;
  if (var == "NAV_HEADING") m_os.heading = value;
  if (var == "NAV_SPEED") m_os.speed = value;
}

// ---------------------------------------------------------------- iteration

Postings ContactManager::iterate(double now, std::vector<std::string>* events) {
  Postings out;
  out.swap(m_pending);
  for (auto& [name, c] : m_contacts) updateContact(c, now);
  if (m_settings.alert_verbose)
    for (const auto& name : m_new_contacts)
      out.push_back(Posting::text("ALERT_VERBOSE", "new_contact=" + name));
  m_new_contacts.clear();
  if (!m_settings.hold_alerts_for_helm || m_helm_heard) judgeAlerts(now, out, events);
  if (m_settings.early_warning_time > 0) earlyWarnings(now, out);
  retire(now, out);
  postSummaries(now, out);
  postRangeReports(now, out);
  postRadii(now, out);
  return out;
}

void ContactManager::updateContact(ManagedContact& c, double now) {
  const ContactRecord& r = c.record;
  const double made = r.utc > 0 && r.utc <= now ? r.utc : c.received;
  c.age = std::max(0.0, now - made);
  const MotionState reported = r.motion();
  const MotionState ext = extrapolate(reported, c.age, m_settings.decay);
  c.range = rangeBetween(m_os, reported);
  c.range_ext = rangeBetween(m_os, ext);
  // Alerts are judged on the reported position, as the original's ALERT_VERBOSE shows
  // (range_actual): a behavior spawned by the alert starts from that same report.
  c.cpa = CPAEngine(m_os, reported).cpaOnPresentLeg(-1);
  c.roc = -rangeRate(m_os, ext);
}

bool ContactManager::alertApplies(const ContactAlert& alert, const ManagedContact& c) const {
  return alert.valid() && alert.filter.passes(c.record);
}

void ContactManager::postFlags(const std::vector<MissionFlag>& flags, const ContactRecord& c,
                               Postings& out, std::vector<std::string>* events) {
  for (const auto& flag : flags) {
    const std::string value = expandAlertMacros(flag.value, c);
    out.push_back(flagPosting(flag, value));
    if (events) events->push_back(flag.var + "=" + value);
  }
}

void ContactManager::judgeAlerts(double now, Postings& out, std::vector<std::string>* events) {
  (void)now;
  for (const ContactAlert& alert : m_alerts) {
    if (!alert.valid()) continue;
    const double cpa_range = alert.effectiveCpaRange();
    for (auto& [name, c] : m_contacts) {
      bool& alerted = c.alerted[alert.id];
      // In alert while within the alert range, or within the CPA range on a leg that brings
      // it within the alert range (guide 49.3.1); out of it as soon as neither holds.
      const bool in_alert =
          alertApplies(alert, c) &&
          (c.range <= alert.alert_range || (c.range <= cpa_range && c.cpa <= alert.alert_range));
      if (in_alert == alerted) continue;
      alerted = in_alert;
      if (in_alert) {
        ++c.alerts_total;
        postFlags(alert.on_flags, c.record, out, events);
      } else {
        postFlags(alert.off_flags, c.record, out, events);
      }
      if (m_settings.alert_verbose) {
        std::string v = "contact=" + name + ",alert_id=" + alert.id +
                        (in_alert ? ",off-->alerted" : ",alerted-->off") +
                        ",alert_range=" + fmt(alert.alert_range, 1) +
                        ",alert_range_cpa=" + fmt(cpa_range, 1) +
                        ",range_actual=" + fmt(c.range, 1);
        if (in_alert) v += ",range_cpa=" + fmt(c.cpa, 1);
        out.push_back(Posting::text("ALERT_VERBOSE", v));
      }
    }
  }
}

void ContactManager::earlyWarnings(double now, Postings& out) {
  const double t_warn = m_settings.early_warning_time;
  for (auto& [name, c] : m_contacts) {
    double alert_range = -1;
    for (const ContactAlert& alert : m_alerts)
      if (alertApplies(alert, c)) alert_range = std::max(alert_range, alert.alert_range);
    const auto lookup = [&](const std::string& macro) -> std::optional<std::string> {
      if (macro == "CONTACT") return name;
      if (macro == "RNG") return fmt(c.range, 1);
      if (macro == "RNG_EXT") return fmt(c.range_ext, 1);
      if (macro == "UTC") return fmt(now, 2);
      if (macro == "CPA") return fmt(c.closest_since_warning, 1);
      if (macro == "ROC") return fmt(c.roc, 2);
      return std::nullopt;
    };
    if (c.warned_range < 0) {
      // Warned t_warn seconds before the alert range would be reached at this rate of
      // closure.
      if (alert_range < 0 || c.roc <= 0 || c.range_ext <= alert_range) continue;
      if ((c.range_ext - alert_range) / c.roc > t_warn) continue;
      c.warned_range = c.range_ext;
      c.closest_since_warning = c.range_ext;
      for (const auto& f : m_settings.early_warning_flags)
        out.push_back(flagPosting(f, expandMacros(f.value, lookup)));
      continue;
    }
    c.closest_since_warning = std::min(c.closest_since_warning, c.range_ext);
    // A margin of 5 % keeps a contact hovering at the warning range from thrashing.
    if (c.range_ext > 1.05 * c.warned_range) {
      for (const auto& f : m_settings.cease_warning_flags)
        out.push_back(flagPosting(f, expandMacros(f.value, lookup)));
      c.warned_range = -1;
    }
  }
}

void ContactManager::retire(double now, Postings& out) {
  (void)now;
  const ContactManagerSettings& s = m_settings;
  auto retireOne = [&](std::map<std::string, ManagedContact>::iterator it, bool normal) {
    if (normal) {
      // A contact leaving in alert goes out of it as it would by range; a culled one does
      // not (guide 49.7.2).
      for (const ContactAlert& alert : m_alerts)
        if (it->second.alerted[alert.id])
          postFlags(alert.off_flags, it->second.record, out, nullptr);
    }
    m_newly_retired.push_back(it->first);
    return m_contacts.erase(it);
  };
  for (auto it = m_contacts.begin(); it != m_contacts.end();) {
    const ManagedContact& c = it->second;
    const bool stale = c.age > s.contact_max_age;
    const bool far = s.reject_range >= 0 && c.range_ext > s.reject_range;
    const bool outside = !s.filter.regionPasses(c.record.x, c.record.y);
    it = (stale || far || outside) ? retireOne(it, true) : std::next(it);
  }
  if (m_contacts.size() > s.max_contacts) {
    for (auto it = m_contacts.begin();
         it != m_contacts.end() && m_contacts.size() > s.max_contacts;)
      it = it->second.age > s.contact_max_age / 2 ? retireOne(it, false) : std::next(it);
  }
  while (m_contacts.size() > s.max_contacts) {
    auto farthest = std::max_element(m_contacts.begin(), m_contacts.end(), [](auto& a, auto& b) {
      return a.second.range_ext < b.second.range_ext;
    });
    retireOne(farthest, false);
  }
  if (m_newly_retired.empty()) return;
  // Every retired contact shows in at least one posting before the list is trimmed.
  for (const auto& name : m_newly_retired) m_retired.push_back(name);
  m_newly_retired.clear();
  std::string list;
  for (const auto& name : m_retired) list += (list.empty() ? "" : ",") + name;
  out.push_back(Posting::text("CONTACTS_RETIRED", list));
  while (m_retired.size() > std::max(1u, s.max_retired_history)) m_retired.pop_front();
}

std::string ContactManager::alertedList() const {
  std::string out;
  for (const auto& [name, c] : m_contacts)
    for (const auto& [id, on] : c.alerted)
      if (on) out += "(" + name + "," + id + ")";
  return out;
}

std::string ContactManager::unalertedList() const {
  std::string out;
  for (const auto& [name, c] : m_contacts)
    for (const ContactAlert& alert : m_alerts) {
      auto it = c.alerted.find(alert.id);
      if (alert.valid() && (it == c.alerted.end() || !it->second))
        out += "(" + name + "," + alert.id + ")";
    }
  return out;
}

std::string ContactManager::recap() const {
  std::string out;
  for (const auto& [name, c] : m_contacts)
    out += (out.empty() ? "" : " # ") + std::string("vname=") + name +
           ",range=" + fmt(c.range_ext) + ",age=" + fmt(c.age);
  return out;
}

void ContactManager::postOnChange(Postings& out, const std::string& var, const std::string& value) {
  auto it = m_last_posted.find(var);
  if (it != m_last_posted.end() && it->second == value) return;
  if (it == m_last_posted.end() && value.empty()) {
    m_last_posted[var] = value;
    return;
  }
  m_last_posted[var] = value;
  out.push_back(Posting::text(var, value));
}

void ContactManager::postOnChange(Postings& out, const std::string& var, double value) {
  const std::string key = "#" + doubleToStringX(value, 6);
  auto it = m_last_posted.find(var);
  if (it != m_last_posted.end() && it->second == key) return;
  m_last_posted[var] = key;
  out.push_back(Posting::number(var, value));
}

void ContactManager::postSummaries(double now, Postings& out) {
  const ContactManagerSettings& s = m_settings;
  if (!m_contacts.empty()) {
    auto closest = std::min_element(m_contacts.begin(), m_contacts.end(), [](auto& a, auto& b) {
      return a.second.range_ext < b.second.range_ext;
    });
    if (s.post_closest_range)
      postOnChange(out, "CONTACT_CLOSEST_RANGE", std::round(closest->second.range_ext));
    if (closest->first != m_closest) {
      m_closest = closest->first;
      out.push_back(Posting::text("CONTACT_CLOSEST", m_closest));
      out.push_back(Posting::number("CONTACT_CLOSEST_TIME", now));
    }
    if (s.post_closest_relbng) {
      const ContactRecord& r = closest->second.record;
      postOnChange(out, "CONTACT_CLOSEST_RELBNG", std::round(relativeBearing(m_os, r.x, r.y)));
    }
    if (s.post_all_ranges) {
      std::vector<double> ranges;
      for (const auto& [name, c] : m_contacts) ranges.push_back(c.range_ext);
      std::sort(ranges.begin(), ranges.end());
      std::string list;
      for (double r : ranges) list += (list.empty() ? "" : ",") + fmt(r);
      postOnChange(out, "CONTACT_RANGES", list);
    }
  }
  unsigned int alerted = 0;
  for (const auto& [name, c] : m_contacts)
    if (std::any_of(c.alerted.begin(), c.alerted.end(), [](auto& a) { return a.second; }))
      ++alerted;
  // The count goes out with each change of the alerted list, as the original's log shows.
  const std::string alerted_list = alertedList();
  if (alerted_list != m_last_posted["CONTACTS_ALERTED"]) {
    out.push_back(Posting::number("CONTACTS_COUNT", alerted));
    out.push_back(Posting::text("CONTACTS_ALERTED", alerted_list));
    m_last_posted["CONTACTS_ALERTED"] = alerted_list;
  }
  std::string list;
  for (const auto& [name, c] : m_contacts) list += (list.empty() ? "" : ",") + name;
  postOnChange(out, "CONTACTS_LIST", list);
  if (s.recap_interval >= 0 && (m_last_recap < 0 || now - m_last_recap >= s.recap_interval)) {
    m_last_recap = now;
    out.push_back(Posting::text("CONTACTS_RECAP", recap()));
  }
}

void ContactManager::postRangeReports(double now, Postings& out) {
  for (auto it = m_reports.begin(); it != m_reports.end();) {
    RangeReport& r = it->second;
    if (now > r.expires) {
      it = m_reports.erase(it);
      continue;
    }
    std::string list;
    for (const auto& [name, c] : m_contacts) {
      if (c.range_ext > r.range) continue;
      if (!r.group.empty() && !MOOSStrCmp(r.group, c.record.group)) continue;
      if (!r.type.empty() && !MOOSStrCmp(r.type, c.record.type)) continue;
      list += (list.empty() ? "" : ",") + name;
    }
    if (!r.posted || r.refresh_due || list != r.last_posted) {
      out.push_back(Posting::text(r.var, list));
      r.last_posted = list;
      r.posted = true;
      r.refresh_due = false;
    }
    ++it;
  }
}

void ContactManager::postRadii(double now, Postings& out) {
  if (!m_display_request) m_display_radii = m_settings.display_radii;
  auto circle = [&](double radius, const std::string& label, const std::string& color) {
    out.push_back(Posting::text("VIEW_CIRCLE", "x=" + fmt(m_os.x) + ",y=" + fmt(m_os.y) +
                                                   ",radius=" + fmt(radius) + ",label=" + label +
                                                   ",edge_color=" + color + ",time=" + fmt(now) +
                                                   ",duration=3,vertex_size=0,edge_size=1"));
  };
  if (m_display_radii) {
    const std::string id = m_display_id.empty() ? m_settings.display_radii_id : m_display_id;
    const ContactAlert* shown = nullptr;
    for (const ContactAlert& a : m_alerts)
      if (a.alert_range >= 0 && (id.empty() || a.id == id)) {
        shown = &a;
        break;
      }
    // One circle, as the original's Berta log shows it: the CPA range as configured (the
    // alert range when none is), drawn in the alert range's color.
    if (shown)
      circle(shown->cpa_range >= 0 ? shown->cpa_range : shown->alert_range, "alert_" + m_ownship,
             m_settings.alert_range_color);
  }
  if (m_settings.early_warning_radii && m_settings.early_warning_time > 0) {
    double alert_range = -1;
    for (const ContactAlert& a : m_alerts) alert_range = std::max(alert_range, a.alert_range);
    if (alert_range >= 0)
      circle(alert_range + m_os.speed * m_settings.early_warning_time, "ewarn_" + m_ownship,
             m_settings.ewarn_radii_color);
  }
}
