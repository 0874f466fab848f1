// The uFldNodeComms engine (users guide ch. 95), free of MOOS.
//
// It keeps the latest node report of every vehicle and, on each iterate(), passes each
// updated report on as NODE_REPORT_<DEST> to every other vehicle that the range rules
// (CommsRange.h), the groups, staleness and min_rpt_interval allow. Node messages are routed
// to NODE_MESSAGE_<DEST> under the same range rule without the critical range, and subject to
// min_msg_interval per source and max_msg_length. Each delivery may post a VIEW_COMMS_PULSE.
//
// Reports are forwarded re-serialized, with X/Y filled in from LAT/LON when the sender
// reports only earth coordinates (pNodeReporter's coord_policy_global), as the original does.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "CommsRange.h"
#include "MOOSGeodesy.h"
#include "NodeRecord.h"
#include "Posting.h"

struct NodeCommsConfig {
  CommsRangeRule range;
  double stale_time = 5;      // s without a report: a vehicle receives nothing
  double stale_forget = 100;  // s without a report: a vehicle is forgotten
  size_t max_msg_length = 1000;
  double min_msg_interval = 30;  // s between message attempts of one source
  double min_rpt_interval = -1;  // s between reports from one vehicle to another (< 0 off)
  bool groups = false;           // reports only within a group (outside critical range)
  bool msg_groups = false;       // messages only within a group
  std::string ignore_group;      // reports of this group are dropped
  double pulse_duration = 10;
  bool view_node_rpt_pulses = true;
  std::string msg_color = "white";
  double shared_reports_interval = -1;    // real s between NODE_REPORT_UNC per vehicle (< 0 off)
  std::map<std::string, double> stealth;  // by upper-case vehicle name
  std::map<std::string, double> earange;
};

class NodeComms {
 public:
  struct Vehicle {
    std::string name;  // as its reports give it
    NodeRecord record;
    std::string report;  // the forwarded form
    std::optional<double> x, y;
    double last_rx = 0;
    double first_rx = 0;
    unsigned reports_rx = 0;
    unsigned reports_sent_to = 0;  // reports of others delivered to this vehicle
    unsigned msgs_rx = 0;          // messages from this vehicle
    double last_msg_rx = 0;
    unsigned msgs_sent_to = 0;  // messages delivered to this vehicle
    std::optional<double> last_msg_attempt;
    bool updated = false;
    bool unc_pending = false;
    double last_unc_real = -1;
    std::set<std::string> full_report_from;       // UNC_FULL_REPORT_REQ pending senders
    std::map<std::string, double> last_rpt_sent;  // by recipient
    std::string pulse_color;
  };
  struct MessageStats {
    unsigned received = 0;
    unsigned sent = 0;
    unsigned invalid = 0;
    unsigned missing_info = 0;
    unsigned stale_receiver = 0;
    unsigned too_recent = 0;
    unsigned too_long = 0;
    unsigned range_too_far = 0;
    unsigned group_mismatch = 0;
    unsigned blocked() const {
      return invalid + missing_info + stale_receiver + too_recent + too_long + range_too_far +
             group_mismatch;
    }
  };

  explicit NodeComms(NodeCommsConfig config);
  // Earth coordinates of reports are turned into local X/Y with this datum.
  void setGeodesy(const CMOOSGeodesy& geo) { geodesy_ = geo; }

  // NODE_REPORT / NODE_REPORT_LOCAL. False if it does not parse or is of the ignored group.
  bool handleReport(const std::string& spec, double now);
  // NODE_MESSAGE: handled at the next iterate(), after that iteration's reports.
  void handleMessage(const std::string& spec) { pending_msgs_.push_back(spec); }
  // "vname=alpha, stealth=0.75" / "vname=alpha, earange=1.5".
  bool handleStealth(const std::string& spec);
  bool handleEarange(const std::string& spec);
  // The next report of every other vehicle reaches `vname` whatever the rules.
  void handleFullReportRequest(const std::string& vname);
  // true (0.1 s), false, or an interval in real seconds.
  bool setSharedReports(const std::string& value);
  void setViewReportPulses(bool on) { config_.view_node_rpt_pulses = on; }

  Postings iterate(double now, double real_now);
  std::vector<std::string> takeEvents();

  const NodeCommsConfig& config() const { return config_; }
  const std::map<std::string, Vehicle>& vehicles() const { return vehicles_; }
  unsigned reportsReceived() const { return reports_rx_; }
  unsigned reportsSent() const { return reports_sent_; }
  const MessageStats& messageStats() const { return msg_stats_; }
  unsigned staleVehicles(double now) const;

 private:
  bool stale(const Vehicle& v, double now) const { return now - v.last_rx > config_.stale_time; }
  double stealthOf(const std::string& key) const;
  double earangeOf(const std::string& key) const;
  std::optional<double> rangeBetween(const Vehicle& a, const Vehicle& b) const;
  void forwardReport(const std::string& src_key, Vehicle& src, double now, Postings& out);
  void routeMessage(const std::string& spec, double now, Postings& out);
  Posting pulse(const Vehicle& src, const Vehicle& dest, const std::string& label,
                const std::string& color, double now) const;

  NodeCommsConfig config_;
  std::optional<CMOOSGeodesy> geodesy_;
  std::map<std::string, Vehicle> vehicles_;  // by upper-case name
  std::vector<std::string> pending_msgs_;
  unsigned reports_rx_ = 0;
  unsigned reports_sent_ = 0;
  MessageStats msg_stats_;
  std::vector<std::string> events_;
};
