#include "UFldShoreBroker.h"

#include <iomanip>

#include "MBUtils.h"
#include "MOOSTime.h"
#include "PostingSink.h"

UFldShoreBroker::UFldShoreBroker() {
  SetAppSynopsis(
      "uFldShoreBroker brokers the connections of vehicles (nodes) to the shoreside: it answers "
      "each NODE_BROKER_PING with a NODE_BROKER_ACK and asks the local pShare (PSHARE_CMD) to "
      "bridge the configured variables to each new vehicle.\n"
      "Note: [qbridge = FOO] is shorthand for [bridge = src=FOO_$V, alias=FOO] and "
      "[bridge = src=FOO_ALL, alias=FOO].");
  Params()
      .add(
          "bridge", "src=<var>[, alias=<var>]", "",
          "a variable bridged to every node; $V/$v/$N in src expand per node",
          [this](const std::string& v, std::string& why) {
            auto b = BridgeSpec::parse(v, why);
            if (b) m_lines.push_back({false, {*b}, {}});
            return b.has_value();
          },
          true)
      .add(
          "qbridge", "<var>[, <var>...]", "", "FOO: bridge FOO_ALL and FOO_$V to FOO in each node",
          [this](const std::string& v, std::string& why) {
            auto specs = qbridgeSpecs(v, why);
            if (!specs) return false;
            BridgeLine line{true, *specs, {}};
            for (const std::string& n : parseString(v, ','))
              if (!stripBlankEnds(n).empty()) line.names.push_back(stripBlankEnds(n));
            m_lines.push_back(line);
            return true;
          },
          true)
      .add("keyword", m_keyword, "pings must carry this key to be answered (default: none)")
      .add(
          "try_vnode", "<host:port>", "",
          "a node pShare route offered this shore (TRY_SHORE_HOST) every 30 s",
          [this](const std::string& v, std::string& why) {
            const std::string r = removeWhite(v);
            if (r.empty()) return why = "expected <host:port>", false;
            m_try_vnodes.push_back(r);
            return true;
          },
          true)
      .add("warning_on_stale", m_warning_on_stale,
           "run warning for a known node not heard from in 20 s")
      .add("auto_bridge_appcast", m_auto_bridge_appcast, "qbridge APPCAST_REQ automatically")
      .add("auto_bridge_realmcast", m_auto_bridge_realmcast, "qbridge REALMCAST_REQ automatically")
      .add("auto_bridge_mhash", m_auto_bridge_mhash, "bridge MISSION_HASH automatically");
  Interface()
      .subscribes("PHI_HOST_INFO", "this host's information, from pHostInfo")
      .subscribes("NODE_BROKER_PING", "a node's ping, from uFldNodeBroker")
      .subscribes("PSHARE_OUTPUT_SUMMARY", "the shares pShare has in place")
      .publishes("NODE_BROKER_ACK_<VNAME>", "the ack for a node (shared as NODE_BROKER_ACK)")
      .publishes("NODE_BROKER_VACK", "the name of each node acked")
      .publishes("PSHARE_CMD", "share requests to the local pShare")
      .publishes("UFSB_NODE_COUNT", "the number of known nodes")
      .publishes("UFSB_QBRIDGE_VARS", "the qbridge variables")
      .publishes("UFSB_BRIDGE_VARS", "the variables bridged so far")
      .publishes("TRY_SHORE_HOST", "this shore's route, for try_vnode nodes");
}

bool UFldShoreBroker::OnStartUp() {
  AppCastingMOOSApp::OnStartUp();
  ShoreBrokerConfig c;
  c.keyword = m_keyword;
  c.try_vnode_routes = m_try_vnodes;
  c.time_warp = GetMOOSTimeWarp();
  // The original requests bridges from the last configuration line to the first, then its
  // automatic ones (m2_berta log).
  for (auto it = m_lines.rbegin(); it != m_lines.rend(); ++it) {
    appendUniqueBridges(c.bridges, it->bridges);
    if (it->quick)
      c.qbridge_names.insert(it->names.begin(), it->names.end());
    else
      for (const BridgeSpec& b : it->bridges) c.listed_bridge_srcs.insert(b.src);
  }
  std::string unused;
  if (m_auto_bridge_realmcast) {
    appendUniqueBridges(c.bridges, *qbridgeSpecs("REALMCAST_REQ", unused));
    c.qbridge_names.insert("REALMCAST_REQ");
  }
  if (m_auto_bridge_appcast) {
    appendUniqueBridges(c.bridges, *qbridgeSpecs("APPCAST_REQ", unused));
    c.qbridge_names.insert("APPCAST_REQ");
  }
  if (m_auto_bridge_mhash) {
    appendUniqueBridges(c.bridges, {{"MISSION_HASH", "MISSION_HASH"}});
    c.listed_bridge_srcs.insert("MISSION_HASH");
  }
  m_broker = std::make_unique<ShoreBroker>(c);
  registerVariables();
  return true;
}

bool UFldShoreBroker::OnConnectToServer() {
  AppCastingMOOSApp::OnConnectToServer();
  registerVariables();
  return true;
}

void UFldShoreBroker::registerVariables() {
  for (const char* v : {"PHI_HOST_INFO", "NODE_BROKER_PING", "PSHARE_OUTPUT_SUMMARY"})
    Register(v, 0);
}

bool UFldShoreBroker::OnNewMail(MOOSMSG_LIST& mail) {
  AppCastingMOOSApp::OnNewMail(mail);
  const double now = MOOSTime();
  for (const CMOOSMsg& msg : mail) {
    const std::string& key = msg.GetKey();
    if (key == "PHI_HOST_INFO")
      m_broker->handleHostInfo(msg.GetString());
    else if (key == "NODE_BROKER_PING")
      m_broker->handlePing(msg.GetString(), now);
    else if (key == "PSHARE_OUTPUT_SUMMARY")
      m_broker->handleOutputSummary(msg.GetString());
  }
  for (const std::string& e : m_broker->takeEvents()) reportEvent(e);
  return true;
}

void UFldShoreBroker::updateStaleWarnings() {
  std::set<std::string> stale;
  for (const std::string& n : m_broker->staleNodes(MOOSTime())) stale.insert(n);
  auto text = [](const std::string& n) { return "Node " + n + " not heard from in over 20 s"; };
  for (const std::string& n : stale)
    if (!m_stale_warned.count(n)) reportRunWarning(text(n));
  for (const std::string& n : m_stale_warned)
    if (!stale.count(n)) retractRunWarning(text(n));
  m_stale_warned = stale;
}

bool UFldShoreBroker::Iterate() {
  AppCastingMOOSApp::Iterate();
  notifyPostings(*this, m_broker->iterate(MOOSTime(), m_iteration));
  for (const std::string& e : m_broker->takeEvents()) reportEvent(e);
  if (m_warning_on_stale) updateStaleWarnings();
  AppCastingMOOSApp::PostReport();
  return true;
}

bool UFldShoreBroker::buildReport() {
  const ShoreBroker& b = *m_broker;
  const std::string bar(59, '=');
  m_msgs << "\n Total PHI_HOST_INFO    received: " << b.hostInfoReceived() << "\n";
  m_msgs << " Total NODE_BROKER_PING received: " << b.pingsReceived() << "\n";
  m_msgs << " Total NODE_BROKER_ACK    posted: " << b.acksPosted() << "\n";
  m_msgs << " Total PSHARE_CMD         posted: " << b.pshareCmdsPosted() << "\n\n";
  m_msgs << bar << "\n            Shoreside Node(s) Information:\n" << bar << "\n\n";
  m_msgs << b.host().reportLines() << "\n";
  m_msgs << bar << "\n             Vehicle Node Information:\n" << bar << "\n\n";
  auto row = [this](const std::string& n, const std::string& ip, const std::string& st,
                    const std::string& el, const std::string& r, const std::string& sk) {
    m_msgs << std::left << std::setw(10) << n << std::setw(17) << ip << std::setw(8) << st
           << std::setw(7) << el << std::setw(22) << r << sk << "\n";
  };
  row("Node", "IP", "", "Elap", "pShare", "");
  row("Name", "Address", "Status", "Time", "Input Route(s)", "Skew");
  row("----", "-------", "------", "----", "--------------", "----");
  const double now = MOOSTime();
  for (const ShoreBroker::VNode& n : b.nodes()) {
    const double elapsed = now - n.last_ping;
    const std::string status = elapsed > ShoreBroker::kStaleTime ? "stale" : "ok";
    const std::vector<std::string> routes = parseString(n.record.pshare_iroutes, '&');
    for (size_t i = 0; i < std::max<size_t>(routes.size(), 1); ++i) {
      const std::string r = i < routes.size() ? routes[i] : "";
      if (i == 0)
        row(n.name, n.record.hostip, status, doubleToString(elapsed, 1), r,
            doubleToString(n.skew, 4));
      else
        row("", "", "", "", r, "");
    }
  }
  return true;
}
