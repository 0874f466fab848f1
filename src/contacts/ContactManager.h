// pContactMgrV20's logic without MOOS (users guide ch. 49): contact records kept from node
// reports, alerts judged per contact against ownship, the CONTACTS_* summaries, closest
// contact reports, custom range reports, retirement, disabling and early warnings. The app
// feeds it mail and the MOOS time and posts what iterate() returns.
#pragma once

#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ContactAlert.h"
#include "ContactManagerSettings.h"
#include "ContactRecord.h"
#include "MotionState.h"
#include "Posting.h"
#include "RangeReport.h"

class CMOOSGeodesy;

// One contact as the manager tracks it.
struct ManagedContact {
  ContactRecord record;
  double received = 0;                  // MOOS time of the latest report
  double age = 0;                       // s since the report was made
  double range = 0;                     // m to the reported position
  double range_ext = 0;                 // m to the position extrapolated to now
  double cpa = 0;                       // m, ownship and the contact holding their present legs
  double roc = 0;                       // rate of closure, m/s (positive while closing)
  std::map<std::string, bool> alerted;  // by alert id
  unsigned int alerts_total = 0;        // on-transitions ever
  // Early warning: the range when it was given (< 0: none pending) and the closest since.
  double warned_range = -1;
  double closest_since_warning = 0;
};

class ContactManager {
 public:
  // `ownship`: the community's vehicle name; its own reports are not contacts.
  explicit ContactManager(std::string ownship);

  ContactManagerSettings& settings() { return m_settings; }
  const ContactManagerSettings& settings() const { return m_settings; }
  // LAT/LON conversion for the lazy_lat_lon and force_lat_lon policies (may stay null).
  void setGeodesy(const CMOOSGeodesy* geodesy) { m_geodesy = geodesy; }

  // An `alert` line of the mission file; false with `error` for a configuration warning.
  // Mission-file lines lose their white space, as the original's (its Berta log posts
  // "name=ben#contact=ben" for val="name=$[VNAME] # contact=$[VNAME]").
  bool addAlertConfig(const std::string& line, std::string& error);
  // Ranges for alerts that give none (pBasicContactMgr's default_alert_range and
  // default_cpa_range; < 0: none), for the alerts so far and those to come.
  void setDefaultRanges(double alert_range, double cpa_range);
  // BCM_ALERT_REQUEST mail from `source`; false with `error` for a run warning.
  bool handleAlertRequest(const std::string& request, const std::string& source,
                          std::string& error);
  // BCM_REPORT_REQUEST mail.
  bool handleReportRequest(const std::string& request, double now, std::string& error);
  // BCM_DISPLAY_RADII: true/on, false/off, toggle, or an alert id.
  void handleDisplayRadii(const std::string& value);
  // Mail to the disable_var / enable_var.
  void handleDisable(const std::string& value);
  void handleEnable(const std::string& value);
  void noteHelmHeard() { m_helm_heard = true; }

  // A NODE_REPORT; false when it cannot be read (ownship's own and filtered-out reports are
  // readable and return true).
  bool handleNodeReport(const std::string& report, double now);
  // NAV_X, NAV_Y, NAV_HEADING or NAV_SPEED; other names are ignored.
  void handleNav(const std::string& var, double value);

  // One iteration at MOOS time `now`: alerts, retirement, summaries, visuals. Appcast
  // events (each alert posting) go to `events` when given.
  Postings iterate(double now, std::vector<std::string>* events = nullptr);

  const std::vector<ContactAlert>& alerts() const { return m_alerts; }
  const std::map<std::string, ManagedContact>& contacts() const { return m_contacts; }
  const std::map<std::string, RangeReport>& rangeReports() const { return m_reports; }
  const std::deque<std::string>& retired() const { return m_retired; }
  unsigned int alertRequests() const { return m_alert_requests; }
  bool displayRadii() const { return m_display_radii; }
  const MotionState& ownship() const { return m_os; }
  std::string alertedList() const;
  std::string unalertedList() const;
  std::string recap() const;

 private:
  bool applyAlert(const std::string& line, const std::string& source, std::string& error);
  void updateContact(ManagedContact& c, double now);
  bool alertApplies(const ContactAlert& alert, const ManagedContact& c) const;
  void judgeAlerts(double now, Postings& out, std::vector<std::string>* events);
  void postFlags(const std::vector<MissionFlag>& flags, const ContactRecord& c, Postings& out,
                 std::vector<std::string>* events);
  void earlyWarnings(double now, Postings& out);
  void retire(double now, Postings& out);
  void postSummaries(double now, Postings& out);
  void postRangeReports(double now, Postings& out);
  void postRadii(double now, Postings& out);
  void handleAble(const std::string& value, bool disable);
  void postAbleFlags(const std::vector<MissionFlag>& flags, Postings& out);
  // Posts var = value when it differs from what was last posted there.
  void postOnChange(Postings& out, const std::string& var, const std::string& value);
  void postOnChange(Postings& out, const std::string& var, double value);

  std::string m_ownship;
  ContactManagerSettings m_settings;
  const CMOOSGeodesy* m_geodesy = nullptr;
  MotionState m_os;
  bool m_helm_heard = false;

  void fillDefaultRanges(ContactAlert& alert) const;

  std::vector<ContactAlert> m_alerts;
  unsigned int m_alert_requests = 0;
  double m_default_alert_range = -1;
  double m_default_cpa_range = -1;
  std::map<std::string, ManagedContact> m_contacts;
  std::vector<std::string> m_new_contacts;  // arrived since the last iteration
  std::deque<std::string> m_retired;
  std::vector<std::string> m_newly_retired;
  std::map<std::string, RangeReport> m_reports;
  std::optional<bool> m_display_request;  // BCM_DISPLAY_RADII since start-up
  bool m_display_radii = false;
  std::string m_display_id;

  std::vector<std::string> m_disabled;  // in order of disabling
  std::string m_recent_disable = "none";
  std::string m_recent_enable = "none";
  Postings m_pending;  // made by mail handlers, posted at the next iteration

  std::string m_closest;
  double m_last_recap = -1;
  std::map<std::string, std::string> m_last_posted;
};
