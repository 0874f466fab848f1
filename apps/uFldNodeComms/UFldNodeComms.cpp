#include "UFldNodeComms.h"

#include <iomanip>

#include "MBUtils.h"
#include "MOOSGeodesy.h"
#include "MOOSTime.h"
#include "PostingSink.h"

namespace {
ParamTable::Handler number(double& target, bool non_negative) {
  return [&target, non_negative](const std::string& v, std::string& why) {
    double d = 0;
    if (!setDoubleOnString(d, v) || (non_negative && d < 0))
      return why = non_negative ? "expected a number >= 0" : "expected a number", false;
    target = d;
    return true;
  };
}

ParamTable::Handler factor(std::map<std::string, double>& target, const std::string& field) {
  return [&target, field](const std::string& v, std::string& why) {
    auto f = parseVehicleFactor(v, field);
    if (!f) return why = "expected vname=<name>, " + field + "=<number>", false;
    target[f->first] = f->second;
    return true;
  };
}

ParamTable::Handler accepted() {
  return [](const std::string&, std::string&) { return true; };
}
}  // namespace

UFldNodeComms::UFldNodeComms() {
  SetAppSynopsis(
      "uFldNodeComms passes node reports (NODE_REPORT_<VNAME>) and node messages "
      "(NODE_MESSAGE_<VNAME>) between vehicles, within the comms range as modified by stealth "
      "and earange, the critical range (reports), groups, staleness and rate limits.");
  NodeCommsConfig& c = m_config;
  ParamTable& t = Params();
  t.add("comms_range", "double >= 0", "100", "range (m) outside which nothing is passed",
        number(c.range.comms_range, true));
  t.add("critical_range", "double >= 0", "30", "range (m) within which reports always pass",
        number(c.range.critical_range, true));
  t.add("stale_time", "double >= 0", "5", "s without a report before a vehicle gets nothing",
        number(c.stale_time, true));
  t.add("max_msg_length", "int >= 0", "1000", "characters allowed in a message's string_val",
        [&c](const std::string& v, std::string& why) {
          double d = 0;
          if (!setNonNegDoubleOnString(d, v)) return why = "expected a number >= 0", false;
          c.max_msg_length = static_cast<size_t>(d);
          return true;
        });
  t.add("min_msg_interval", "double", "30", "s between message attempts of one vehicle",
        number(c.min_msg_interval, false));
  for (const char* n : {"min_rpt_interval", "min_report_interval"})
    t.add(n, "double", "-1", "s between reports from one vehicle to another (-1: no limit)",
          number(c.min_rpt_interval, false));
  t.add("groups", c.groups, "reports only between vehicles of one group (outside critical range)");
  t.add("msg_groups", c.msg_groups, "messages only between vehicles of one group");
  t.add("ignore_group", c.ignore_group, "node reports of this group are ignored");
  t.add("stealth", "vname=<name>, stealth=<0..1>", "", "a vehicle heard only closer than normal",
        factor(c.stealth, "stealth"), true);
  t.add("earange", "vname=<name>, earange=<1..10>", "", "a vehicle that hears farther than normal",
        factor(c.earange, "earange"), true);
  t.add("pulse_duration", "double >= 0", "10", "s a VIEW_COMMS_PULSE stays visible",
        number(c.pulse_duration, true));
  t.add("view_node_rpt_pulses", c.view_node_rpt_pulses, "post a pulse for each report passed");
  t.add("msg_color", c.msg_color, "fill color of message pulses");
  t.add("msg_repeat_color", "color", "light_green",
        "accepted; repeated (mediated) messages are not implemented", accepted());
  t.add("shared_node_reports", "true|false|<secs>", "false",
        "re-post reports as NODE_REPORT_UNC at most every 0.1 (or <secs>) real seconds",
        [&c](const std::string& v, std::string& why) {
          auto interval = parseSharedReportsInterval(v);
          if (!interval) return why = "expected true, false or seconds", false;
          c.shared_reports_interval = *interval;
          return true;
        });
  t.add("verbose", "bool", "false", "accepted; the appcast shows the status", accepted());
  t.add("debug", "bool", "false", "accepted; the appcast shows the status", accepted());
  Interface()
      .subscribes("NODE_REPORT, NODE_REPORT_LOCAL", "vehicles' node reports")
      .subscribes("NODE_MESSAGE", "node messages from vehicles")
      .subscribes("UNC_STEALTH", "vname=<name>, stealth=<0..1>")
      .subscribes("UNC_EARANGE", "vname=<name>, earange=<1..10>")
      .subscribes("UNC_FULL_REPORT_REQ", "<vname>: the next report of every vehicle reaches it")
      .subscribes("UNC_SHARED_NODE_REPORTS", "true, false or seconds (NODE_REPORT_UNC)")
      .subscribes("UNC_VIEW_NODE_RPT_PULSES", "true or false")
      .publishes("NODE_REPORT_<VNAME>", "reports of other vehicles for VNAME")
      .publishes("NODE_MESSAGE_<VNAME>", "messages for VNAME")
      .publishes("NODE_REPORT_UNC", "rate-limited copies of all reports (when enabled)")
      .publishes("VIEW_COMMS_PULSE", "a pulse for each report or message passed");
}

bool UFldNodeComms::OnStartUp() {
  AppCastingMOOSApp::OnStartUp();
  m_comms = std::make_unique<NodeComms>(m_config);
  double lat = 0, lon = 0;
  CMOOSGeodesy geo;
  if (m_MissionReader.GetValue("LatOrigin", lat) && m_MissionReader.GetValue("LongOrigin", lon) &&
      geo.Initialise(lat, lon))
    m_comms->setGeodesy(geo);
  registerVariables();
  return true;
}

bool UFldNodeComms::OnConnectToServer() {
  AppCastingMOOSApp::OnConnectToServer();
  registerVariables();
  return true;
}

void UFldNodeComms::registerVariables() {
  for (const char* v :
       {"NODE_REPORT", "NODE_REPORT_LOCAL", "NODE_MESSAGE", "UNC_STEALTH", "UNC_EARANGE",
        "UNC_FULL_REPORT_REQ", "UNC_SHARED_NODE_REPORTS", "UNC_VIEW_NODE_RPT_PULSES"})
    Register(v, 0);
}

bool UFldNodeComms::OnNewMail(MOOSMSG_LIST& mail) {
  AppCastingMOOSApp::OnNewMail(mail);
  const double now = MOOSTime();
  for (const CMOOSMsg& msg : mail) {
    const std::string& key = msg.GetKey();
    const std::string value = msg.GetAsString();
    bool ok = true;
    if (key == "NODE_REPORT" || key == "NODE_REPORT_LOCAL")
      m_comms->handleReport(msg.GetString(), now);
    else if (key == "NODE_MESSAGE")
      m_comms->handleMessage(msg.GetString());
    else if (key == "UNC_STEALTH")
      ok = m_comms->handleStealth(value);
    else if (key == "UNC_EARANGE")
      ok = m_comms->handleEarange(value);
    else if (key == "UNC_FULL_REPORT_REQ")
      m_comms->handleFullReportRequest(value);
    else if (key == "UNC_SHARED_NODE_REPORTS")
      ok = m_comms->setSharedReports(value);
    else if (key == "UNC_VIEW_NODE_RPT_PULSES") {
      bool on = true;
      ok = setBooleanOnString(on, value);
      if (ok) m_comms->setViewReportPulses(on);
    }
    if (!ok) reportRunWarning("Bad " + key + ": " + value);
  }
  return true;
}

bool UFldNodeComms::Iterate() {
  AppCastingMOOSApp::Iterate();
  notifyPostings(*this, m_comms->iterate(MOOSTime(), MOOSPacingTime()));
  for (const std::string& e : m_comms->takeEvents()) reportEvent(e);
  AppCastingMOOSApp::PostReport();
  return true;
}

bool UFldNodeComms::buildReport() {
  const NodeComms& n = *m_comms;
  const NodeCommsConfig& c = n.config();
  const double now = MOOSTime();
  const std::string bar(38, '=');
  m_msgs << "Configuration:  \n";
  m_msgs << "       Comms Range: " << doubleToStringX(c.range.comms_range, 2) << "\n";
  m_msgs << "    Critical Range: " << doubleToStringX(c.range.critical_range, 2) << "\n";
  m_msgs << "        Stale Drop: " << doubleToStringX(c.stale_time, 2) << "\n";
  m_msgs << "       Stale Foget: " << doubleToStringX(c.stale_forget, 2) << "\n";
  m_msgs << "   Max Message Len: " << c.max_msg_length << "\n";
  m_msgs << "   Min Message Int: " << doubleToStringX(c.min_msg_interval, 2) << "\n";
  m_msgs << "   Min Report  Int: " << doubleToStringX(c.min_rpt_interval, 2) << "\n";
  m_msgs << "Apply Group (reps): " << boolToString(c.groups) << "\n";
  m_msgs << "Apply Group (msgs): " << boolToString(c.msg_groups) << "\n";
  m_msgs << "     Share Reports: "
         << (c.shared_reports_interval < 0
                 ? "false"
                 : "true (" + doubleToStringX(c.shared_reports_interval, 2) + ")")
         << "\n\n";
  m_msgs << "Node Report Summary\n" << bar << "\n";
  m_msgs << "     Total Received: " << std::left << std::setw(10) << n.reportsReceived()
         << "Elapsed      Rate\n";
  for (const auto& [key, v] : n.vehicles()) {
    const double span = now - v.first_rx;
    const double rate = span > 0 ? v.reports_rx / span : 0;
    m_msgs << std::right << std::setw(19) << key << ": " << std::left << std::setw(10)
           << v.reports_rx << "(" << doubleToString(now - v.last_rx, 1) << ")      ["
           << doubleToString(rate, 2) << "]\n";
  }
  m_msgs << "     --------------- \n";
  m_msgs << "         Total Sent: " << n.reportsSent() << "\n";
  for (const auto& [key, v] : n.vehicles())
    if (v.reports_sent_to > 0)
      m_msgs << std::right << std::setw(19) << key << ": " << v.reports_sent_to << "\n";
  m_msgs << "     --------------- \n";
  m_msgs << "     Stale Vehicles: " << n.staleVehicles(now) << "\n\n";

  const NodeComms::MessageStats& s = n.messageStats();
  m_msgs << "Node Message Summary\n" << bar << "\n";
  m_msgs << "    Total Msgs Received: " << s.received << "\n";
  for (const auto& [key, v] : n.vehicles())
    if (v.msgs_rx > 0)
      m_msgs << std::right << std::setw(22) << key << ": " << v.msgs_rx << "   ("
             << doubleToString(now - v.last_msg_rx, 1) << ")\n";
  m_msgs << "     ------------------ \n";
  m_msgs << "            Total Sent: " << s.sent << "\n";
  for (const auto& [key, v] : n.vehicles())
    if (v.msgs_sent_to > 0)
      m_msgs << std::right << std::setw(22) << key << ": " << v.msgs_sent_to << "\n";
  m_msgs << "     ------------------ \n";
  m_msgs << "    Total Blocked Msgs: " << s.blocked() << "\n";
  m_msgs << "               Invalid: " << s.invalid << "\n";
  m_msgs << "          Missing Info: " << s.missing_info << "\n";
  m_msgs << "        Stale Receiver: " << s.stale_receiver << "\n";
  m_msgs << "            Too Recent: " << s.too_recent << "\n";
  m_msgs << "          Msg Too Long: " << s.too_long << "\n";
  m_msgs << "         Range Too Far: " << s.range_too_far << "\n";
  m_msgs << "        Group Mismatch: " << s.group_mismatch << "\n";
  return true;
}
