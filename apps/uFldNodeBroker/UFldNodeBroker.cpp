#include "UFldNodeBroker.h"

#include <iomanip>

#include "MBUtils.h"
#include "MOOSTime.h"
#include "PostingSink.h"

UFldNodeBroker::UFldNodeBroker() {
  SetAppSynopsis(
      "uFldNodeBroker brokers the connection of a vehicle (node) to a shoreside community: it "
      "pings candidate shoreside pShare routes with NODE_BROKER_PING and, once a "
      "NODE_BROKER_ACK arrives, asks the local pShare (PSHARE_CMD) to bridge the configured "
      "variables to the shoreside.");
  Params()
      .add(
          "try_shore_host", "pshare_route=<host:port>", "",
          "a candidate shoreside pShare input route for the pings",
          [this](const std::string& v, std::string& why) {
            std::string route = removeWhite(v);
            if (strBegins(tolower(route), "pshare_route=")) route = route.substr(13);
            if (route.empty()) return why = "expected pshare_route=<host:port>", false;
            m_try_hosts.push_back(v);
            return true;
          },
          true)
      .add(
          "bridge", "src=<var>[, alias=<var>]", "",
          "a variable bridged to the shoreside once it is connected",
          [this](const std::string& v, std::string& why) {
            auto b = BridgeSpec::parse(v, why);
            if (b) m_bridge_lines.push_back(*b);
            return b.has_value();
          },
          true)
      .add("keyword", m_keyword, "acks must carry this key (default: none)")
      .add("auto_bridge_appcast", m_auto_bridge_appcast,
           "bridge APPCAST to the shoreside automatically")
      .add("auto_bridge_realmcast", m_auto_bridge_realmcast,
           "bridge REALMCAST, WATCHCAST and REALMCAST_CHANNELS to the shoreside automatically");
  Interface()
      .subscribes("PHI_HOST_INFO", "this host's information, from pHostInfo")
      .subscribes("NODE_BROKER_ACK", "a shoreside's acknowledgement, from uFldShoreBroker")
      .subscribes("TRY_SHORE_HOST", "another candidate route: pshare_route=<host:port>")
      .publishes("NODE_BROKER_PING_<N>", "ping for candidate shore N (shared as NODE_BROKER_PING)")
      .publishes("PSHARE_CMD", "share requests to the local pShare")
      .publishes("NODE_PSHARE_VARS", "the variables bridged to the shoreside");
}

bool UFldNodeBroker::OnStartUp() {
  AppCastingMOOSApp::OnStartUp();
  NodeBrokerConfig c;
  c.try_routes = m_try_hosts;
  c.keyword = m_keyword;
  c.time_warp = GetMOOSTimeWarp();
  // The original requests bridges from the last configuration line to the first, then its
  // automatic ones (m2_berta and m34_bo_alpha logs).
  std::vector<BridgeSpec> bridges(m_bridge_lines.rbegin(), m_bridge_lines.rend());
  if (m_auto_bridge_realmcast)
    appendUniqueBridges(bridges, {{"REALMCAST", "REALMCAST"},
                                  {"WATCHCAST", "WATCHCAST"},
                                  {"REALMCAST_CHANNELS", "REALMCAST_CHANNELS"}});
  if (m_auto_bridge_appcast) appendUniqueBridges(bridges, {{"APPCAST", "APPCAST"}});
  appendUniqueBridges(bridges, {{"NODE_PSHARE_VARS", "NODE_PSHARE_VARS"}});
  c.bridges = bridges;
  m_broker = std::make_unique<NodeBroker>(c);
  if (m_try_hosts.empty()) reportConfigWarning("No try_shore_host configured");
  registerVariables();
  return true;
}

bool UFldNodeBroker::OnConnectToServer() {
  AppCastingMOOSApp::OnConnectToServer();
  registerVariables();
  return true;
}

void UFldNodeBroker::registerVariables() {
  for (const char* v : {"PHI_HOST_INFO", "NODE_BROKER_ACK", "TRY_SHORE_HOST"}) Register(v, 0);
}

bool UFldNodeBroker::OnNewMail(MOOSMSG_LIST& mail) {
  AppCastingMOOSApp::OnNewMail(mail);
  for (const CMOOSMsg& msg : mail) {
    const std::string& key = msg.GetKey();
    if (key == "PHI_HOST_INFO")
      m_broker->handleHostInfo(msg.GetString());
    else if (key == "NODE_BROKER_ACK")
      m_broker->handleAck(msg.GetString());
    else if (key == "TRY_SHORE_HOST" && m_broker->addTryHost(msg.GetString()))
      reportEvent("New try_shore_host: " + msg.GetString());
  }
  return true;
}

bool UFldNodeBroker::Iterate() {
  AppCastingMOOSApp::Iterate();
  notifyPostings(*this, m_broker->iterate(MOOSTime()));
  AppCastingMOOSApp::PostReport();
  return true;
}

bool UFldNodeBroker::buildReport() {
  const NodeBroker& b = *m_broker;
  const std::string bar(59, '=');
  m_msgs << "  Total OK  PHI_HOST_INFO      received: " << b.hostInfoOk() << "\n";
  m_msgs << "  Total BAD PHI_HOST_INFO      received: " << b.hostInfoBad() << "\n";
  m_msgs << "  Total HOST_INFO changes      received: " << b.hostInfoChanges() << "\n";
  m_msgs << "  Total          PSHARE_CMD      posted: " << b.pshareCmdsPosted() << "\n";
  m_msgs << "  Total BAD NODE_BROKER_ACK    received: " << b.badAcks() << "\n\n";
  m_msgs << bar << "\n      Vehicle Node Information:\n" << bar << "\n\n";
  m_msgs << b.host().reportLines() << "\n";
  m_msgs << bar << "\n      Shoreside Node(s) Information:\n" << bar << "\n\n";
  auto row = [this](const std::string& a, const std::string& r, const std::string& s,
                    const std::string& k, const std::string& ip, const std::string& w) {
    m_msgs << std::left << std::setw(11) << a << std::setw(22) << r << std::setw(7) << s
           << std::setw(7) << k << std::setw(16) << ip << w << "\n";
  };
  row("Community", "", "Pings", "Pings", "IP", "Time");
  row("Name", "Route", "Sent", "Acked", "Address", "Warp");
  row("---------", "-----", "-----", "-----", "-------", "----");
  for (const NodeBroker::TryHost& t : b.tryHosts())
    row(t.shore_community, t.route, uintToString(t.pings_sent), uintToString(t.acks), t.shore_ip,
        t.shore_warp);

  const bool p1 = b.hostValid();
  const bool p2 = !b.tryHosts().empty();
  const bool p3 = b.anyPingSent();
  const bool p4 = !b.shores().empty();
  const bool p5 = b.anyShoreBridged();
  auto yn = [](bool v) { return v ? "(Y)" : "(N)"; };
  m_msgs << "\nPhase Completion Summary:\n------------------------\n";
  m_msgs << "Phase 1: " << yn(p1) << " Valid Host information retrieved (iroutes).\n";
  m_msgs << "Phase 2: " << yn(p2) << " Valid TryHosts (" << b.tryHosts().size()
         << ") configured.\n";
  m_msgs << "Phase 3: " << yn(p3) << " NODE_BROKER_PINGS are being sent to TryHosts.\n";
  m_msgs << "Phase 4: " << yn(p4) << " A Valid NODE_BROKER_ACK has been received.\n";
  m_msgs << "Phase 5: " << yn(p5) << " pShare requested to share user vars with shoreside.\n";
  if (p1 && p2 && p3 && p4 && p5)
    m_msgs << "All Phases complete. Things should be working as configured.\n";
  else if (!p1)
    m_msgs << "Hint: is pHostInfo running, and pShare (for its input routes)?\n";
  else if (!p2)
    m_msgs << "Hint: configure try_shore_host = pshare_route=<host:port>.\n";
  else if (!p4)
    m_msgs << "Hint: is the shoreside's uFldShoreBroker running, at the same time warp, and "
              "does its pShare listen on the try_shore_host route?\n";
  return true;
}
