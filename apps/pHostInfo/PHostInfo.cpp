#include "PHostInfo.h"

#include "MBUtils.h"
#include "MOOSTime.h"
#include "PostingSink.h"

PHostInfo::PHostInfo() {
  SetAppSynopsis(
      "pHostInfo determines the IP address of the machine it runs on and posts it, with the "
      "MOOSDB port, time warp and pShare input routes, as PHI_HOST_INFO for the uField "
      "brokers. Posts are repeated on HOST_INFO_REQUEST and every 10 seconds.\n\n"
      "  --HOSTIP=<HostIP>\n      Force the use of the given IP address as the reported IP\n"
      "      address ignoring any other auto-discovered IP address.");
  Params()
      .add("temp_file_dir", m_temp_file_dir,
           "accepted for compatibility: interfaces are read from the kernel, no files are written")
      .add("default_hostip", m_options.default_hostip,
           "IP address used if none can otherwise be determined")
      .add("default_hostip_force", m_options.force_hostip,
           "IP address reported instead of any auto-discovered one")
      .add("prefer_interface", m_options.prefer_interface,
           "interface preferred when several have an address (eth0, eth1, wlan0, wifi, usb0...)");
  Interface()
      .subscribes("HOST_INFO_REQUEST", "re-determine and re-post the host information")
      .subscribes("PSHARE_INPUT_SUMMARY", "pShare's input routes")
      .publishes("PHI_HOST_IP", "the single best guess of the host's IP address")
      .publishes("PHI_HOST_IP_ALL", "all IP addresses found, comma-separated")
      .publishes("PHI_HOST_IP_VERBOSE", "the addresses with their source, LABEL=IP,...")
      .publishes("PHI_HOST_PORT_DB", "the port of this community's MOOSDB")
      .publishes("PHI_HOST_INFO",
                 "community=,hostip=,port_db=,port_udp=,pshare_iroutes=,hostip_alts=,timewarp=");
}

bool PHostInfo::OnStartUp() {
  AppCastingMOOSApp::OnStartUp();
  if (auto forced = CommandLine().value("HOSTIP")) m_options.force_hostip = *forced;
  HostInfoSettings s;
  s.ip = m_options;
  s.community = m_host_community.empty() ? GetCommunityName() : m_host_community;
  s.port_db = intToString(GetServerPort());
  s.timewarp = doubleToStringX(GetMOOSTimeWarp(), 6);
  m_publisher = std::make_unique<HostInfoPublisher>(s);
  registerVariables();
  return true;
}

bool PHostInfo::OnConnectToServer() {
  AppCastingMOOSApp::OnConnectToServer();
  registerVariables();
  return true;
}

void PHostInfo::registerVariables() {
  Register("HOST_INFO_REQUEST", 0);
  Register("PSHARE_INPUT_SUMMARY", 0);
}

bool PHostInfo::OnNewMail(MOOSMSG_LIST& mail) {
  AppCastingMOOSApp::OnNewMail(mail);
  for (const CMOOSMsg& msg : mail) {
    if (msg.GetKey() == "HOST_INFO_REQUEST")
      m_publisher->requestRepost();
    else if (msg.GetKey() == "PSHARE_INPUT_SUMMARY")
      m_publisher->onInputSummary(msg.GetString());
  }
  return true;
}

bool PHostInfo::Iterate() {
  AppCastingMOOSApp::Iterate();
  notifyPostings(*this, m_publisher->iterate(MOOSTime(), systemInterfaces()));
  AppCastingMOOSApp::PostReport();
  return true;
}

bool PHostInfo::buildReport() {
  const HostIPResult& r = m_publisher->lastResult();
  const HostRecord& h = m_publisher->lastRecord();
  std::string ip = r.ip;
  if (r.forced) ip += "  (default hostip forced)";
  if (r.defaulted) ip += "  (no address found: default hostip)";
  std::string all;
  for (const std::string& a : r.all) all += (all.empty() ? "" : ",") + a;
  m_msgs << "\n";
  m_msgs << "  PHI_HOST_IP:          " << ip << "\n";
  m_msgs << "  PHI_HOST_IP_ALL:      " << all << "\n\n";
  m_msgs << "  PHI_HOST_IP_VERBOSE:  " << r.verbose << "\n\n";
  m_msgs << "  PHI_HOST_PORT:        " << h.port_db << "\n";
  m_msgs << "  PHI_PSHARES_IROUTES:  " << m_publisher->iroutes() << "\n";
  m_msgs << "  PHI_HOST_INFO:        " << (h.community.empty() ? "" : h.hostInfoSpec()) << "\n";
  return true;
}
