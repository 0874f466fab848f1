#include "PContactMgr.h"

#include <iomanip>

#include "MBUtils.h"
#include "MOOSTime.h"
#include "PostingSink.h"
#include "ReportTable.h"

namespace {

ParamTable::Handler nonNeg(double& target) {
  return [&target](const std::string& v, std::string& why) {
    if (!setNonNegDoubleOnString(target, v)) return why = "expected a number >= 0", false;
    return true;
  };
}

// A number, or "off" (stored as -1).
ParamTable::Handler numberOrOff(double& target) {
  return [&target](const std::string& v, std::string& why) {
    if (tolower(v) == "off") {
      target = -1;
      return true;
    }
    if (!setNonNegDoubleOnString(target, v)) return why = "expected a number >= 0 or off", false;
    return true;
  };
}

ParamTable::Handler count(unsigned int& target, unsigned int lo, unsigned int hi) {
  return [&target, lo, hi](const std::string& v, std::string& why) {
    unsigned int n = 0;
    if (!setUIntOnString(n, v) || n < lo || n > hi)
      return why = "expected a whole number in [" + uintToString(lo) + "," + uintToString(hi) + "]",
             false;
    target = n;
    return true;
  };
}

ParamTable::Handler flags(std::vector<MissionFlag>& target) {
  return [&target](const std::string& v, std::string& why) {
    auto f = MissionFlag::parse(v);
    if (!f) return why = "expected VAR = value", false;
    target.push_back(*f);
    return true;
  };
}

ParamTable::Handler filter(ExclusionFilter& target, const std::string& name) {
  return [&target, name](const std::string& v, std::string& why) {
    if (!target.setParam(name, v))
      return why = name.find("region") != std::string::npos ? "expected a convex polygon"
                                                            : "expected a comma-separated list",
             false;
    return true;
  };
}

}  // namespace

PContactMgr::PContactMgr(const std::string& program) {
  SetAppSynopsis(
      "The contact manager deals with other known vehicles in its vicinity. It handles "
      "incoming reports perhaps received via a sensor application or over a communications "
      "link. Minimally it posts summary reports to the MOOSDB, but may also be configured to "
      "post alerts with user-configured content about one or more of the contacts." +
      std::string(program == "pBasicContactMgr"
                      ? " pBasicContactMgr is the older name of pContactMgrV20; both run the "
                        "same manager and read the same parameters."
                      : ""));
  declareParams();
  Interface()
      .subscribes("NODE_REPORT", "a report about a contact")
      .subscribes("NAV_X, NAV_Y, NAV_HEADING, NAV_SPEED", "ownship's navigation")
      .subscribes("BCM_ALERT_REQUEST", "an alert configuration, as an `alert` line")
      .subscribes("BCM_REPORT_REQUEST", "var=V, range=R[, group=G][, type=T][, refresh=true]")
      .subscribes("BCM_DISPLAY_RADII", "true/on, false/off, toggle or an alert id")
      .subscribes("IVPHELM_STATE", "the helm is up (hold_alerts_for_helm)")
      .subscribes("<disable_var>, <enable_var>", "a contact id, or a BHV_ABLE_FILTER request")
      .publishes("<on_flag>, <off_flag>", "the alerts' postings")
      .publishes("ALERT_VERBOSE", "each new contact and alert transition (alert_verbose)")
      .publishes("CONTACTS_LIST, CONTACTS_ALERTED, CONTACTS_COUNT", "on change")
      .publishes("CONTACTS_RETIRED", "retired contacts, when any retire")
      .publishes("CONTACTS_RECAP", "vname=,range=,age= per contact, every recap_interval")
      .publishes("CONTACT_CLOSEST, CONTACT_CLOSEST_TIME", "the closest contact, when it changes")
      .publishes("CONTACT_CLOSEST_RANGE, CONTACT_RANGES", "post_closest_range, post_all_ranges")
      .publishes("BHV_ABLE_FILTER", "disable/enable requests for the helm")
      .publishes("VIEW_CIRCLE", "the alert range around ownship (display_radii)")
      .publishes("<var of a BCM_REPORT_REQUEST>", "contacts within its range, on change");
}

void PContactMgr::declareParams() {
  ContactManagerSettings& s = m_settings;
  ParamTable& t = Params();
  t.add(
      "alert", "id=..,on_flag=..,off_flag=..,alert_range=..,cpa_range=..", "",
      "a part of an alert, keyed by id (guide 49.2.2)",
      [this](const std::string& v, std::string&) {
        m_alert_lines.push_back(v);
        return true;
      },
      true);
  t.keepQuotes();
  t.add("decay", "start,end", "15,30", "extrapolation: full speed until start s, none after end",
        [&s](const std::string& v, std::string& why) {
          if (!s.decay.set(v)) return why = "expected two numbers, 0 <= start <= end", false;
          return true;
        });
  for (const char* n : {"contact_max_age", "max_contact_age"})
    t.add(n, "double >= 0", "600", "s without a report before a contact retires",
          nonNeg(s.contact_max_age));
  t.add("reject_range", "double >= 0 | off", "2000", "m beyond which contacts are dropped",
        numberOrOff(s.reject_range));
  t.add("max_contacts", "int >= 1", "500", "contacts kept at most (the rest are culled)",
        count(s.max_contacts, 1, 1000000));
  for (const char* n : {"max_retired_history", "max_retired_hist"})
    t.add(n, "int [1,50]", "5", "retired contacts listed in CONTACTS_RETIRED",
          count(s.max_retired_history, 1, 50));
  for (const char* n : {"recap_interval", "contacts_recap_interval"})
    t.add(n, "double >= 0 | off", "1", "s between CONTACTS_RECAP posts",
          numberOrOff(s.recap_interval));
  t.add("range_report_timeout", "double >= 0", "10", "s a BCM_REPORT_REQUEST stays served",
        nonNeg(s.range_report_timeout));
  t.add("range_report_maxsize", "int >= 1", "20", "custom reports served at once",
        count(s.range_report_maxsize, 1, 100000));
  t.add("post_closest_range", s.post_closest_range, "post CONTACT_CLOSEST_RANGE");
  t.add("post_all_ranges", s.post_all_ranges, "post CONTACT_RANGES");
  t.add("post_closest_relbng", s.post_closest_relbng, "post CONTACT_CLOSEST_RELBNG");
  t.add("display_radii", s.display_radii, "post the alert range as VIEW_CIRCLE");
  t.add("display_radii_id", s.display_radii_id, "the alert whose range is shown");
  for (const char* n : {"alert_range_color", "default_alert_range_color"})
    t.add(n, s.alert_range_color, "color of the alert range circle");
  for (const char* n : {"cpa_range_color", "default_cpa_range_color"})
    t.add(n, s.cpa_range_color, "color of the CPA range circle (accepted)");
  t.add("default_alert_range", "double >= 0", "unset",
        "alert range of alerts that give none (pBasicContactMgr)", nonNeg(m_default_alert_range));
  t.add("default_cpa_range", "double >= 0", "unset",
        "CPA range of alerts that give none (pBasicContactMgr)", nonNeg(m_default_cpa_range));
  t.add("alert_verbose", s.alert_verbose, "post ALERT_VERBOSE");
  t.add("contact_local_coords", "verbatim|lazy_lat_lon|force_lat_lon", "verbatim",
        "local coordinates from LAT/LON (guide 49.9)",
        [&s](const std::string& v, std::string& why) {
          auto p = coordPolicyFromString(v);
          if (!p) return why = "expected verbatim, lazy_lat_lon or force_lat_lon", false;
          s.coord_policy = *p;
          return true;
        });
  t.add("ownship_group", s.ownship_group, "ownship's group");
  t.add("ownship_type", s.ownship_type, "ownship's vehicle type");
  for (const char* n : {"match_name", "ignore_name", "match_type", "ignore_type", "match_group",
                        "ignore_group", "match_region", "ignore_region"})
    t.add(n, "list|polygon", "", "global exclusion filter (guide 49.5)", filter(s.filter, n), true);
  t.add("strict_ignore", "bool", "true", "unknown type/group fails an ignore filter",
        filter(s.filter, "strict_ignore"));
  t.add("disable_var", s.disable_var, "variable of disable requests");
  t.add("enable_var", s.enable_var, "variable of enable requests");
  t.add("able_flag", "VAR = value", "", "posted when a contact is disabled or enabled",
        flags(s.able_flags), true);
  t.add("disable_flag", "VAR = value", "", "posted when a contact is disabled",
        flags(s.disable_flags), true);
  t.add("enable_flag", "VAR = value", "", "posted when a contact is enabled", flags(s.enable_flags),
        true);
  t.add("early_warning_time", "double", "-1 (off)", "s before the alert range to warn",
        [&s](const std::string& v, std::string& why) {
          if (!setDoubleOnString(s.early_warning_time, v)) return why = "expected a number", false;
          return true;
        });
  t.add("early_warning_flag", "VAR = value", "", "posted at an early warning",
        flags(s.early_warning_flags), true);
  t.add("cease_warning_flag", "VAR = value", "", "posted when a warned contact opens range",
        flags(s.cease_warning_flags), true);
  t.add("early_warning_radii", s.early_warning_radii, "post the early warning circle");
  t.add("ewarn_radii_color", s.ewarn_radii_color, "color of the early warning circle");
  t.add("hold_alerts_for_helm", s.hold_alerts_for_helm, "no alerts before IVPHELM_STATE is heard");
}

bool PContactMgr::OnStartUp() {
  AppCastingMOOSApp::OnStartUp();
  m_mgr = std::make_unique<ContactManager>(m_host_community);
  m_mgr->settings() = m_settings;
  double lat = 0, lon = 0;
  if (m_MissionReader.GetValue("LatOrigin", lat) && m_MissionReader.GetValue("LongOrigin", lon) &&
      m_geodesy.Initialise(lat, lon))
    m_mgr->setGeodesy(&m_geodesy);
  else if (m_settings.coord_policy != CoordPolicy::Verbatim)
    reportConfigWarning("contact_local_coords needs LatOrigin and LongOrigin");
  for (const auto& line : m_alert_lines) {
    std::string error;
    if (!m_mgr->addAlertConfig(line, error)) reportConfigWarning(error);
  }
  m_mgr->setDefaultRanges(m_default_alert_range, m_default_cpa_range);
  registerVariables();
  return true;
}

bool PContactMgr::OnConnectToServer() {
  AppCastingMOOSApp::OnConnectToServer();
  registerVariables();
  return true;
}

void PContactMgr::registerVariables() {
  for (const char* v :
       {"NODE_REPORT", "NAV_X", "NAV_Y", "NAV_HEADING", "NAV_SPEED", "BCM_ALERT_REQUEST",
        "BCM_REPORT_REQUEST", "BCM_DISPLAY_RADII", "IVPHELM_STATE"})
    Register(v, 0);
  if (!m_settings.disable_var.empty()) Register(m_settings.disable_var, 0);
  if (!m_settings.enable_var.empty()) Register(m_settings.enable_var, 0);
}

bool PContactMgr::OnNewMail(MOOSMSG_LIST& mail) {
  AppCastingMOOSApp::OnNewMail(mail);
  if (!m_mgr) return true;
  const double now = MOOSTime();
  for (const CMOOSMsg& msg : mail) {
    const std::string& key = msg.GetKey();
    std::string error;
    if (key == "NODE_REPORT") {
      if (!m_mgr->handleNodeReport(msg.GetString(), now))
        reportRunWarning("Unhandled NODE_REPORT: " + msg.GetString());
    } else if (key == "NAV_X" || key == "NAV_Y" || key == "NAV_HEADING" || key == "NAV_SPEED") {
      m_mgr->handleNav(key, msg.GetDouble());
    } else if (key == "BCM_ALERT_REQUEST") {
      if (!m_mgr->handleAlertRequest(msg.GetString(), msg.GetSource(), error))
        reportRunWarning(error);
    } else if (key == "BCM_REPORT_REQUEST") {
      if (!m_mgr->handleReportRequest(msg.GetString(), now, error)) reportRunWarning(error);
    } else if (key == "BCM_DISPLAY_RADII") {
      m_mgr->handleDisplayRadii(msg.GetAsString());
    } else if (key == "IVPHELM_STATE") {
      m_mgr->noteHelmHeard();
    }
    if (!m_settings.disable_var.empty() && key == m_settings.disable_var)
      m_mgr->handleDisable(msg.GetAsString());
    if (!m_settings.enable_var.empty() && key == m_settings.enable_var)
      m_mgr->handleEnable(msg.GetAsString());
  }
  return true;
}

bool PContactMgr::Iterate() {
  AppCastingMOOSApp::Iterate();
  if (m_mgr) {
    std::vector<std::string> events;
    notifyPostings(*this, m_mgr->iterate(MOOSTime(), &events));
    for (const auto& e : events) reportEvent(e);
  }
  AppCastingMOOSApp::PostReport();
  return true;
}

bool PContactMgr::buildReport() {
  if (!m_mgr) return true;
  const ContactManager& m = *m_mgr;
  const ContactManagerSettings& s = m.settings();
  const std::string dashes(49, '-');
  m_msgs << "X/Y from Lat/Lon:    " << boolToString(s.coord_policy != CoordPolicy::Verbatim) << "\n"
         << "Contact Max Age:   " << doubleToStringX(s.contact_max_age) << "\n"
         << "Reject Range:      "
         << (s.reject_range < 0 ? std::string("off") : doubleToStringX(s.reject_range)) << "\n"
         << "BCM_ALERT_REQUESTs: " << m.alertRequests() << "\n"
         << "DisplayRadii:       " << boolToString(m.displayRadii()) << "\n\n";
  m_msgs << "Alert Configurations (" << m.alerts().size() << "):\n" << dashes << "\n";
  int ix = 0;
  for (const ContactAlert& a : m.alerts()) {
    m_msgs << ++ix << " ID: " << a.id << "\n"
           << "  Alert Ranges: " << doubleToStringX(a.alert_range) << "/"
           << doubleToStringX(a.effectiveCpaRange()) << "\n"
           << "  Source: " << a.source << "\n";
    for (const auto& f : a.on_flags) m_msgs << "  OnFlag: " << f.text() << "\n";
    for (const auto& f : a.off_flags) m_msgs << "  OffFlag: " << f.text() << "\n";
    if (!a.filter.empty()) m_msgs << "  Filter: " << a.filter.summary() << "\n";
  }
  std::string list, retired;
  for (const auto& [name, c] : m.contacts()) list += (list.empty() ? "" : ",") + name;
  for (const auto& name : m.retired()) retired += (retired.empty() ? "" : ",") + name;
  m_msgs << "\nAlert Status Summary:\n"
         << dashes << "\n"
         << "  List: " << list << "\n"
         << "  Alerted: " << m.alertedList() << "\n"
         << "  Retired: " << retired << "\n"
         << "    Recap: " << m.recap() << "\n\n";
  m_msgs << "Contact Status Summary:\n" << dashes << "\n";
  ReportTable contacts(
      {{"Contact", "Range", "Alerts", "Alerts"}, {"", "Actual", "Total", "Active"}});
  for (const auto& [name, c] : m.contacts()) {
    unsigned int active = 0;
    for (const auto& [id, on] : c.alerted) active += on ? 1 : 0;
    contacts.addRow(
        {name, doubleToString(c.range, 1), uintToString(c.alerts_total), uintToString(active)});
  }
  m_msgs << contacts.text() << "\nCustom Contact Reports:\n" << dashes << "\n";
  ReportTable reports({{"VarName", "Range", "Group", "VType", "Contacts"}});
  for (const auto& [var, r] : m.rangeReports())
    reports.addRow({var, doubleToStringX(r.range), r.group, r.type, r.last_posted});
  m_msgs << reports.text();
  return true;
}
