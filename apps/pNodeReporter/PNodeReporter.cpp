#include "PNodeReporter.h"

#include "MBUtils.h"
#include "MOOSRandomSeed.h"
#include "MOOSTime.h"

namespace {
ParamTable::Handler nonNeg(double& target) {
  return [&target](const std::string& v, std::string& why) {
    if (!setNonNegDoubleOnString(target, v)) return why = "expected a number >= 0", false;
    return true;
  };
}
ParamTable::Handler boolean(bool& target) {
  return [&target](const std::string& v, std::string& why) {
    if (!setBooleanOnString(target, v)) return why = "expected true or false", false;
    return true;
  };
}
}  // namespace

PNodeReporter::PNodeReporter() {
  SetAppSynopsis(
      "pNodeReporter gathers the vehicle's navigation, platform and helm state into the "
      "NODE_REPORT_LOCAL summary (an AIS-like report) each iteration.");
  declareParams();
  declareInterface();
  PostPidOnConnect();  // the original pNodeReporter posts PNODEREPORTER_PID
}

void PNodeReporter::declareParams() {
  ParamTable& t = Params();
  NodeReporterConfig& c = m_reporter.config();
  t.add("platform_type", c.platform_type, "TYPE field (kayak, uuv, ship...)");
  t.add("vessel_type", c.platform_type, "older name of platform_type");
  t.add("platform_color", c.platform_color, "COLOR field");
  t.add("platform_group", c.group, "GROUP field");
  t.add("group", c.group, "same as platform_group");
  t.add("platform_length", "double >= 0", "0 (by type)", "LENGTH field (m)",
        nonNeg(c.platform_length));
  t.add("platform_beam", "double >= 0", "0", "BEAM field (m)", nonNeg(c.platform_beam));
  for (const char* n : {"nohelm_threshold", "nohelm_thresh"})
    t.add(n, "double >= 0", "5", "s without IVPHELM_STATE before MODE=NOHELM-<secs>",
          nonNeg(c.nohelm_threshold));
  t.add("node_report_output", m_node_report_var, "variable for the node report");
  t.add("plat_report_output", m_plat_report_var, "variable for the platform report");
  t.add("plat_report_summary", m_plat_report_var, "same as plat_report_output");
  t.add(
      "plat_report_input", "<var>, gap=<secs>, alias=<name>", "", "a platform report component",
      [this](const std::string& v, std::string& why) { return m_platform_report.addInput(v, why); },
      true);
  for (const char* n : {"crossfill_policy", "cross_fill_policy"})
    t.add(n, "literal|fill-empty|global|fill-latest", "literal", "local vs global positions",
          [&c](const std::string& v, std::string& why) {
            auto p = parseCrossFillPolicy(v);
            if (!p) return why = "expected literal, fill-empty, global or fill-latest", false;
            c.crossfill = *p;
            return true;
          });
  for (const char* n : {"coord_policy_global", "coord_global_policy"})
    t.add(n, "bool", "false", "report lat/lon only", boolean(c.coord_policy_global));
  t.add("extrap_enabled", "bool", "false", "hold reports back while extrapolation suffices",
        boolean(c.extrap_enabled));
  t.add("extrap_pos_thresh", "double >= 0", "0.25", "m off the extrapolated track forces a report",
        nonNeg(c.extrap_pos_thresh));
  t.add("extrap_hdg_thresh", "double >= 0", "1", "degrees of heading change force a report",
        nonNeg(c.extrap_hdg_thresh));
  t.add("extrap_max_gap", "double >= 0", "5", "s between reports at most",
        nonNeg(c.extrap_max_gap));
  t.add("blackout_interval", "double >= 0", "0", "s between reports at least",
        nonNeg(c.blackout_interval));
  t.add("blackout_variance", "double >= 0", "0", "uniform [-t,t] added to each blackout",
        nonNeg(c.blackout_variance));
  t.add("json_report", "true|false|<VAR>", "false",
        "true: NODE_REPORT_LOCAL in JSON; a variable name: also post JSON there",
        [this](const std::string& v, std::string& why) {
          const std::string s = stripBlankEnds(v);
          if (tolower(s) == "true" || tolower(s) == "false") {
            m_json_only = (tolower(s) == "true");
            m_json_var.clear();
          } else if (!s.empty() && !strContainsWhite(s)) {
            m_json_var = s;
          } else {
            return why = "expected true, false or a variable name", false;
          }
          return true;
        });
  t.add(
      "platform_aspect", "KEY=VAL", "", "static rider added to every report",
      [this](const std::string& v, std::string& why) {
        if (!m_reporter.addAspect(v)) return why = "expected KEY=VAL", false;
        return true;
      },
      true);
  t.add(
      "rider", "var=V, rfid=F, policy=always|updated|<N>|updated+<N>, prec=P", "", "dynamic rider",
      [this](const std::string& v, std::string& why) { return m_reporter.addRider(v, why); }, true);
  t.add("paused", "bool", "false", "start without posting reports", boolean(m_paused));
  t.add("alt_nav_prefix", "string", "", "prefix of an alternate nav solution (e.g. NAV_GT_)",
        [this](const std::string& v, std::string& why) {
          std::string p = toupper(stripBlankEnds(v));
          if (p.empty() || strContainsWhite(p)) return why = "expected a variable prefix", false;
          if (p.back() != '_') p += "_";
          m_alt_prefix = p;
          return true;
        });
  t.add("alt_nav_name", m_alt_name, "NAME of the alternate report ('_X': vehicle name + _X)");
  t.add("alt_nav_group", m_alt_group, "GROUP of the alternate report");
  t.add("nav_grace_period", "double >= 0", "10", "s before missing navigation is a run warning",
        nonNeg(m_nav_grace_period));
}

void PNodeReporter::declareInterface() {
  Interface()
      .subscribes("NAV_X, NAV_Y, NAV_LAT, NAV_LONG", "position")
      .subscribes("NAV_SPEED, NAV_HEADING, NAV_DEPTH, NAV_YAW", "motion")
      .subscribes("IVPHELM_STATE, IVPHELM_SUMMARY, IVPHELM_ALLSTOP", "helm state and modes")
      .subscribes("PNR_PAUSE", "true, false or toggle")
      .subscribes("LOAD_WARNING", "copied into the report")
      .subscribes("MISSION_HASH", "starts odometry for PNR_MHASH")
      .subscribes("<rider and plat_report_input variables>", "report components")
      .publishes("NODE_REPORT_LOCAL", "the node report (node_report_output)")
      .publishes("PLATFORM_REPORT_LOCAL", "the platform report (plat_report_output)")
      .publishes("PNR_MHASH", "mhash=<hash>,ext=<max extent>");
}

bool PNodeReporter::OnStartUp() {
  AppCastingMOOSApp::OnStartUp();
  m_reporter.seed(MOOSRandomSeed(GetAppName()));
  std::string community;
  if (!m_MissionReader.GetValue("Community", community) || community.empty())
    community = GetCommunityName();
  m_reporter.config().name = community;
  double lat = 0;
  double lon = 0;
  CMOOSGeodesy geo;
  const bool geo_ok = m_MissionReader.GetValue("LatOrigin", lat) &&
                      m_MissionReader.GetValue("LongOrigin", lon) && geo.Initialise(lat, lon);
  if (geo_ok) m_reporter.setGeodesy(geo);
  if (!m_alt_prefix.empty()) {
    NodeReporterConfig alt = m_reporter.config();
    alt.name =
        (!m_alt_name.empty() && m_alt_name.front() == '_') ? community + m_alt_name : m_alt_name;
    if (!m_alt_group.empty()) alt.group = m_alt_group;
    m_alt_reporter = NodeReporter(alt);
    if (geo_ok) m_alt_reporter.setGeodesy(geo);
  }
  if (!geo_ok && m_reporter.config().crossfill != CrossFillPolicy::Literal)
    reportConfigWarning("crossfill_policy needs LatOrigin/LongOrigin");
  registerVariables();
  return true;
}

bool PNodeReporter::OnConnectToServer() {
  AppCastingMOOSApp::OnConnectToServer();
  registerVariables();
  return true;
}

void PNodeReporter::registerVariables() {
  for (const char* v : {"NAV_X", "NAV_Y", "NAV_LAT", "NAV_LONG", "NAV_SPEED", "NAV_HEADING",
                        "NAV_DEPTH", "NAV_YAW", "IVPHELM_STATE", "IVPHELM_SUMMARY",
                        "IVPHELM_ALLSTOP", "PNR_PAUSE", "LOAD_WARNING", "MISSION_HASH"})
    Register(v, 0);
  for (const NodeRider& r : m_reporter.riders()) Register(r.var(), 0);
  if (!m_alt_prefix.empty())
    for (const char* v : {"X", "Y", "LAT", "LONG", "SPEED", "HEADING", "DEPTH", "YAW"})
      Register(m_alt_prefix + v, 0);
  for (const std::string& v : m_platform_report.variables()) Register(v, 0);
}

bool PNodeReporter::OnNewMail(MOOSMSG_LIST& mail) {
  AppCastingMOOSApp::OnNewMail(mail);
  const double now = MOOSTime();
  for (const CMOOSMsg& msg : mail) {
    const std::string key = msg.GetKey();
    // Riders and platform-report inputs may name any variable, NAV_* included.
    if (msg.IsDouble())
      m_reporter.onRiderMail(key, msg.GetDouble());
    else
      m_reporter.onRiderMail(key, msg.GetString());
    m_platform_report.onMail(key, msg.GetAsString());

    if (!m_alt_prefix.empty() && strBegins(key, m_alt_prefix)) {
      if (msg.IsDouble())
        m_alt_reporter.onNav(key.substr(m_alt_prefix.size()), msg.GetDouble(), now);
    } else if (strBegins(key, "NAV_")) {
      if (msg.IsDouble()) m_reporter.onNav(key.substr(4), msg.GetDouble(), now);
    } else if (key == "IVPHELM_STATE") {
      m_reporter.onHelmState(msg.GetString(), now);
      m_alt_reporter.onHelmState(msg.GetString(), now);
    } else if (key == "IVPHELM_SUMMARY") {
      m_reporter.onHelmSummary(msg.GetString());
      m_alt_reporter.onHelmSummary(msg.GetString());
    } else if (key == "IVPHELM_ALLSTOP") {
      m_reporter.onAllStop(msg.GetString());
      m_alt_reporter.onAllStop(msg.GetString());
    } else if (key == "LOAD_WARNING") {
      m_reporter.onLoadWarning(msg.GetAsString());
    } else if (key == "MISSION_HASH") {
      if (!m_odometer.onMissionHash(msg.GetString()))
        reportRunWarning("MISSION_HASH without mhash=: " + msg.GetString());
    } else if (key == "PNR_PAUSE") {
      const std::string v = tolower(stripBlankEnds(msg.GetAsString()));
      if (v == "toggle")
        m_paused = !m_paused;
      else if (!setBooleanOnString(m_paused, v))
        reportRunWarning("Bad PNR_PAUSE: " + v);
    }
  }
  return true;
}

bool PNodeReporter::Iterate() {
  AppCastingMOOSApp::Iterate();
  const double now = MOOSTime();
  if (!m_paused) {
    if (auto rec = m_reporter.makeReport(now)) {
      m_last_report = m_json_only ? rec->getJSON() : rec->getSpec();
      Notify(m_node_report_var, m_last_report);
      if (!m_json_var.empty()) Notify(m_json_var, rec->getJSON());
      ++m_posted;
      if (rec->x && rec->y)
        if (auto mh = m_odometer.onPosition(*rec->x, *rec->y)) Notify("PNR_MHASH", *mh);
    }
    if (!m_alt_prefix.empty())
      if (auto alt = m_alt_reporter.makeReport(now)) {
        Notify(m_node_report_var, m_json_only ? alt->getJSON() : alt->getSpec());
        if (!m_json_var.empty()) Notify(m_json_var, alt->getJSON());
      }
    if (auto plat = m_platform_report.makeReport(m_reporter.config().name, now))
      Notify(m_plat_report_var, *plat);
  }
  const std::string missing = "No navigation (NAV_*) received";
  if (m_reporter.reportsMade() == 0 && now - GetAppStartTime() > m_nav_grace_period)
    reportRunWarning(missing);
  else if (m_reporter.reportsMade() > 0)
    retractRunWarning(missing);
  AppCastingMOOSApp::PostReport();
  return true;
}

bool PNodeReporter::buildReport() {
  m_msgs << "Node: " << m_reporter.config().name << (m_paused ? "   (PAUSED)" : "") << "\n";
  m_msgs << "Helm mode: " << m_reporter.helmMode(MOOSTime()) << "\n";
  m_msgs << "Reports posted: " << m_posted << "\n";
  m_msgs << "Last report:\n  " << m_last_report << "\n";
  return true;
}
