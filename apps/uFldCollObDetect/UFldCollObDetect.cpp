#include "UFldCollObDetect.h"

#include "MBUtils.h"
#include "MOOSTime.h"
#include "PostingSink.h"
#include "ReportTable.h"

namespace {
ParamTable::Handler flags(std::vector<MissionFlag>& target) {
  return [&target](const std::string& v, std::string& why) {
    auto f = MissionFlag::parse(v);
    if (!f) return why = "expected VAR = value", false;
    target.push_back(*f);
    return true;
  };
}
}  // namespace

UFldCollObDetect::UFldCollObDetect() {
  SetAppSynopsis(
      "uFldCollObDetect watches every vehicle (NODE_REPORT) against the ground-truth obstacles "
      "(KNOWN_OBSTACLE). A vehicle within encounter_dist of an obstacle is in an encounter; "
      "when it moves out the encounter is rated by its least distance (collision, near miss "
      "or plain encounter) and the flags are posted, with $DIST, $VNAME, $ID, $ENC_CNT, "
      "$MISS_CNT and $COLL_CNT expanded.");
  ObstacleEncounterSettings& s = m_settings;
  ParamTable& t = Params();
  t.add("collision_dist", s.collision_dist, 0, 1e9,
        "least distance (m) under which it is a collision");
  t.add("near_miss_dist", s.near_miss_dist, 0, 1e9,
        "least distance (m) under which it is a near miss");
  t.add("encounter_dist", s.encounter_dist, 0, 1e9, "distance (m) within which an encounter lasts");
  t.add("encounter_flag", "VAR = value", "", "posted for every encounter (repeatable)",
        flags(s.encounter_flags), true);
  t.add("near_miss_flag", "VAR = value", "", "posted for a near miss (repeatable)",
        flags(s.near_miss_flags), true);
  t.add("collision_flag", "VAR = value", "", "posted for a collision (repeatable)",
        flags(s.collision_flags), true);
  Interface()
      .subscribes("NODE_REPORT", "vehicles' positions")
      .subscribes("KNOWN_OBSTACLE", "pts={..},label=..,duration=.. (from uFldObstacleSim)")
      .publishes("<flags>", "the configured encounter, near miss and collision flags")
      .publishes("OB_GLOBAL_MIN", "the least distance of any vehicle to any obstacle so far");
}

bool UFldCollObDetect::OnStartUp() {
  AppCastingMOOSApp::OnStartUp();
  ObstacleEncounterSettings& s = m_settings;
  if (s.near_miss_dist < s.collision_dist) {
    reportConfigWarning("near_miss_dist raised to collision_dist");
    s.near_miss_dist = s.collision_dist;
  }
  if (s.encounter_dist < s.near_miss_dist) {
    reportConfigWarning("encounter_dist raised to near_miss_dist");
    s.encounter_dist = s.near_miss_dist;
  }
  m_detector = std::make_unique<ObstacleEncounters>(s);
  registerVariables();
  return true;
}

bool UFldCollObDetect::OnConnectToServer() {
  AppCastingMOOSApp::OnConnectToServer();
  registerVariables();
  return true;
}

void UFldCollObDetect::registerVariables() {
  Register("NODE_REPORT", 0);
  Register("KNOWN_OBSTACLE", 0);
}

bool UFldCollObDetect::OnNewMail(MOOSMSG_LIST& mail) {
  AppCastingMOOSApp::OnNewMail(mail);
  const double now = MOOSTime();
  for (const CMOOSMsg& msg : mail) {
    if (msg.GetKey() == "NODE_REPORT") {
      if (!m_detector->handleNodeReport(msg.GetString()))
        reportRunWarning("Unreadable NODE_REPORT: " + msg.GetString());
    } else if (msg.GetKey() == "KNOWN_OBSTACLE") {
      if (!m_detector->handleKnownObstacle(msg.GetString(), now))
        reportRunWarning("Unreadable KNOWN_OBSTACLE: " + msg.GetString());
    }
  }
  return true;
}

bool UFldCollObDetect::Iterate() {
  AppCastingMOOSApp::Iterate();
  const size_t before = m_detector->history().size();
  notifyPostings(*this, m_detector->iterate(MOOSTime()));
  const auto& h = m_detector->history();
  for (size_t i = before; i < h.size(); ++i)
    reportEvent(h[i].rank + ": " + h[i].vname + " / " + h[i].obstacle + " at " +
                doubleToString(h[i].dist, 2) + " m");
  AppCastingMOOSApp::PostReport();
  return true;
}

bool UFldCollObDetect::buildReport() {
  const ObstacleEncounters& d = *m_detector;
  const ObstacleEncounterSettings& s = d.settings();
  const std::string bar(44, '=');
  m_msgs << bar << "\n";
  m_msgs << "Configuration:                              \n";
  m_msgs << "  Obstacles: " << d.obstacleCount() << "\n";
  m_msgs << "  Collision Dist: " << doubleToStringX(s.collision_dist) << "\n";
  m_msgs << "  Near Miss Dist: " << doubleToStringX(s.near_miss_dist) << "\n";
  m_msgs << "  Encounter Dist: " << doubleToStringX(s.encounter_dist) << "\n";
  m_msgs << bar << "\n";
  m_msgs << "State:                                  \n";
  m_msgs << "  Total Encounters:  " << d.encounters() << "\n";
  m_msgs << "  Total Near Misses: " << d.nearMisses() << "\n";
  m_msgs << "  Total Collisions:  " << d.collisions() << "\n";
  m_msgs << "  Global Min Dist:   " << doubleToStringX(d.globalMin(), 2) << "\n";
  m_msgs << bar << "\n";
  m_msgs << "Vehicle/Obstacle Curr Distances:            \n";
  for (const auto& [pair, dist] : d.currentEncounters())
    m_msgs << "  " << pair << ": " << doubleToString(dist, 1) << "\n";
  m_msgs << bar << "\n";
  // How many encounters came closer than each threshold (no rows before the first).
  ReportTable table({{"Thresh", "Count", "Total", "Pct"}});
  const auto& h = d.history();
  for (double thresh : {s.collision_dist, s.near_miss_dist, s.encounter_dist}) {
    if (h.empty()) break;
    unsigned int n = 0;
    for (const ObstacleEncounter& e : h)
      if (e.dist < thresh) ++n;
    const std::string pct = doubleToString(100.0 * n / h.size(), 1);
    table.addRow({doubleToStringX(thresh), uintToString(n), uintToString(h.size()), pct});
  }
  m_msgs << table.text();
  return true;
}
