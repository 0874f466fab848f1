#include "PAutoPoke.h"

#include <algorithm>

#include "DBRWSummary.h"
#include "MBUtils.h"
#include "WebOption.h"

PAutoPoke::PAutoPoke() {
  SetAppSynopsis(
      "pAutoPoke posts the configured flags once after connecting to the MOOSDB, when the "
      "required number of nodes (UFSB_NODE_COUNT) and the required apps are present. It "
      "stands in for the person who would click DEPLOY in a headless mission.");
  Params()
      .add(
          "flag", "VAR=value", "none", "a variable and value to post (repeatable)",
          [this](const std::string& v, std::string& why) {
            auto flag = MissionFlag::parse(v);
            if (!flag) return why = "expected VAR=value", false;
            m_flags.push_back(*flag);
            return true;
          },
          true)
      .add("required_nodes", m_required_nodes, "nodes (UFSB_NODE_COUNT) needed before posting")
      .add("required_apps", m_required_apps,
           "apps that must be connected to the MOOSDB before posting (ours)");
  Interface()
      .subscribes("DB_RWSUMMARY", "which apps are connected (for required_apps)")
      .subscribes("UFSB_NODE_COUNT", "vehicles known to the shore broker (for required_nodes)")
      .subscribes("<flag variables>", "their current value, shown in the appcast")
      .publishes("<flag variables>", "the configured flags, once");
}

void PAutoPoke::PrintHelp(std::ostream& out) const {
  AppCastingMOOSApp::PrintHelp(out);
  out << "\nOptions of pAutoPoke:\n";
  printWebOptionHelp(out);
}

bool PAutoPoke::OnStartUp() {
  AppCastingMOOSApp::OnStartUp();
  if (m_required_nodes < 0) {
    reportConfigWarning("required_nodes must not be negative; 0 is used");
    m_required_nodes = 0;
  }
  if (m_flags.empty()) reportConfigWarning("no flag configured: nothing to post");
  registerVariables();
  return true;
}

bool PAutoPoke::OnConnectToServer() {
  AppCastingMOOSApp::OnConnectToServer();
  registerVariables();
  return true;
}

void PAutoPoke::registerVariables() {
  Register("DB_RWSUMMARY", 0);
  Register("UFSB_NODE_COUNT", 0);
  for (const MissionFlag& f : m_flags) Register(f.var, 0);
}

bool PAutoPoke::OnNewMail(MOOSMSG_LIST& mail) {
  AppCastingMOOSApp::OnNewMail(mail);
  for (const CMOOSMsg& msg : mail) {
    const std::string& key = msg.GetKey();
    if (key == "DB_RWSUMMARY") {
      m_apps_present.clear();
      for (const AppReadWrite& app : parseDBRWSummary(msg.GetString()))
        m_apps_present.push_back(app.app);
    } else if (key == "UFSB_NODE_COUNT") {
      double count = 0;
      if (msg.IsDouble())
        m_node_count = msg.GetDouble();
      else if (setDoubleOnString(count, msg.GetString()))
        m_node_count = count;
      else
        reportRunWarning("UFSB_NODE_COUNT is not a number: " + msg.GetString());
    }
  }
  return true;
}

bool PAutoPoke::appPresent(const std::string& app) const {
  return std::any_of(m_apps_present.begin(), m_apps_present.end(),
                     [&](const std::string& a) { return MOOSStrCmp(a, app); });
}

bool PAutoPoke::ready() const {
  if (!IsConnected() || m_node_count < m_required_nodes) return false;
  return std::all_of(m_required_apps.begin(), m_required_apps.end(),
                     [this](const std::string& app) { return appPresent(app); });
}

void PAutoPoke::postFlags() {
  for (const MissionFlag& f : m_flags) {
    if (auto number = f.numberValue(f.value))
      Notify(f.var, *number);
    else
      Notify(f.var, f.value);
  }
  m_posted = true;
  reportEvent("Flags posted: " + std::to_string(m_flags.size()));
}

bool PAutoPoke::Iterate() {
  AppCastingMOOSApp::Iterate();
  if (!m_posted && ready()) postFlags();
  AppCastingMOOSApp::PostReport();
  return true;
}

bool PAutoPoke::buildReport() {
  m_msgs << "Required Nodes:" << m_required_nodes << "\n";
  if (!m_required_apps.empty()) {
    m_msgs << "Required Apps:\n";
    for (const std::string& app : m_required_apps)
      m_msgs << "  " << app << (appPresent(app) ? " (present)" : " (waiting)") << "\n";
  }
  m_msgs << "Flags:\n";
  for (size_t i = 0; i < m_flags.size(); ++i)
    m_msgs << "[" << i << "]: " << m_flags[i].text() << "\n";
  m_msgs << "\nNode Count: " << doubleToStringX(m_node_count, 2) << "\n";
  m_msgs << "flags_posted: " << boolToString(m_posted) << "\n";
  return true;
}
