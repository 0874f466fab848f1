#include "UFldCollisionDetect.h"

#include <algorithm>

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

ParamTable::Handler flags(std::vector<MissionFlag>& target) {
  return [&target](const std::string& v, std::string& why) {
    auto f = MissionFlag::parse(v);
    if (!f) return why = "expected VAR = value", false;
    target.push_back(*f);
    return true;
  };
}

ParamTable::Handler groups(std::vector<std::string>& target) {
  return [&target](const std::string& v, std::string&) {
    for (const auto& g : parseString(v, ','))
      if (!stripBlankEnds(g).empty()) target.push_back(stripBlankEnds(g));
    return true;
  };
}

}  // namespace

UFldCollisionDetect::UFldCollisionDetect() {
  SetAppSynopsis(
      "uFldCollisionDetect monitors pairs of vehicles from their node reports; when the range "
      "between two stops closing, the closest point of approach is rated an encounter, a near "
      "miss or a collision by the configured ranges, counted, and announced with flags.");
  CollisionDetectorSettings& s = m_detector.settings();
  ParamTable& t = Params();
  t.add("encounter_range", "double >= 0", "20",
        "CPA (m) within which two vehicles had an encounter", nonNeg(s.encounter_range));
  t.add("near_miss_range", "double >= 0", "6", "CPA (m) within which it was a near miss",
        nonNeg(s.near_miss_range));
  t.add("collision_range", "double >= 0", "3", "CPA (m) within which it was a collision",
        nonNeg(s.collision_range));
  t.add("encounter_flag", "VAR = value", "",
        "posted at every encounter ($V1 $V2 $UP_V1 $UP_V2 "
        "$IDX $CPA)",
        flags(s.encounter_flags), true);
  t.add("near_miss_flag", "VAR = value", "", "posted at a near miss", flags(s.near_miss_flags),
        true);
  t.add("collision_flag", "VAR = value", "", "posted at a collision", flags(s.collision_flags),
        true);
  t.add(
      "condition", "logic condition", "", "all must hold for encounters to be rated",
      [this](const std::string& v, std::string& why) {
        auto parsed = LogicCondition::parse(v);
        if (!parsed.ok()) return why = parsed.error.describe(), false;
        m_conditions.push_back(*parsed.condition);
        return true;
      },
      true);
  t.add("ignore_group", "group,group,..", "", "pairs with both vehicles in these are skipped",
        groups(s.ignore_groups), true);
  t.add("reject_group", "group,group,..", "", "reports of vehicles in these are dropped",
        groups(s.reject_groups), true);
  t.add("pulse_render", s.pulse_render, "post a VIEW_RANGE_PULSE at each encounter");
  t.add("pulse_range", "double >= 0", "20", "radius (m) of the range pulse", nonNeg(s.pulse_range));
  t.add("pulse_duration", "double >= 0", "10", "s the range pulse shows", nonNeg(s.pulse_duration));
  t.add("report_all_encounters", s.report_all_encounters,
        "UCD_REPORT for every encounter, not only near misses and collisions");
  t.add("post_closest_range", s.post_closest_range, "post UCD_CLOSEST_RANGE each iteration");
  Interface()
      .subscribes("NODE_REPORT", "a report on a vehicle's position")
      .subscribes("<condition variables>", "what the conditions read")
      .publishes("COLLISION_DETECT_PARAMS", "the three ranges, at start-up")
      .publishes("ENCOUNTER_TOTAL, NEAR_MISS_TOTAL, COLLISION_TOTAL",
                 "counts so far (0 at start-up), for pMissionEval conditions")
      .publishes("UCD_REPORT", "cpa=,vname1=,vname2=,rank= per near miss and collision")
      .publishes("UCD_CLOSEST_RANGE, UCD_CLOSEST_RANGE_EVER", "least range now and ever")
      .publishes("VIEW_RANGE_PULSE", "a pulse between the two vehicles at each encounter")
      .publishes("<flags>", "encounter_flag, near_miss_flag, collision_flag");
}

bool UFldCollisionDetect::OnStartUp() {
  AppCastingMOOSApp::OnStartUp();
  for (const auto& w : m_detector.enforceRangeOrder()) reportConfigWarning(w);
  double lat = 0, lon = 0;
  if (m_MissionReader.GetValue("LatOrigin", lat) && m_MissionReader.GetValue("LongOrigin", lon) &&
      m_geodesy.Initialise(lat, lon))
    m_detector.setGeodesy(&m_geodesy);
  registerVariables();
  return true;
}

bool UFldCollisionDetect::OnConnectToServer() {
  AppCastingMOOSApp::OnConnectToServer();
  registerVariables();
  return true;
}

void UFldCollisionDetect::registerVariables() {
  Register("NODE_REPORT", 0);
  for (const auto& c : m_conditions)
    for (const auto& v : c.getVarNames()) Register(v, 0);
}

bool UFldCollisionDetect::OnNewMail(MOOSMSG_LIST& mail) {
  AppCastingMOOSApp::OnNewMail(mail);
  const double now = MOOSTime();
  for (const CMOOSMsg& msg : mail) {
    if (msg.GetKey() == "NODE_REPORT") {
      if (!m_detector.handleNodeReport(msg.GetString(), now))
        reportRunWarning("Unhandled NODE_REPORT: " + msg.GetString());
      continue;
    }
    if (msg.IsDouble())
      m_values.set(msg.GetKey(), LogicValue(msg.GetDouble()));
    else
      m_values.set(msg.GetKey(), LogicValue(msg.GetString()));
  }
  return true;
}

bool UFldCollisionDetect::conditionsHold() const {
  return std::all_of(m_conditions.begin(), m_conditions.end(),
                     [this](const LogicCondition& c) { return c.evaluate(m_values); });
}

bool UFldCollisionDetect::Iterate() {
  AppCastingMOOSApp::Iterate();
  if (!m_started) {
    m_started = true;
    notifyPostings(*this, m_detector.startupPostings());
  }
  m_active = conditionsHold();
  const size_t before = m_detector.encounters().size();
  notifyPostings(*this, m_detector.iterate(MOOSTime(), m_active));
  const auto& all = m_detector.encounters();
  for (size_t i = before; i < all.size(); ++i)
    reportEvent(all[i].v1 + "::" + all[i].v2 + ", cpa=" + doubleToString(all[i].cpa, 2));
  AppCastingMOOSApp::PostReport();
  return true;
}

bool UFldCollisionDetect::buildReport() {
  const CollisionDetectorSettings& s = m_detector.settings();
  const std::string bar(40, '=');
  m_msgs << bar << "\nConfiguration:\n"
         << bar << "\n"
         << "    encounter_dist: " << doubleToString(s.encounter_range, 2) << "\n"
         << "    collision_dist: " << doubleToString(s.collision_range, 2) << "\n"
         << "    near_miss_dist: " << doubleToString(s.near_miss_range, 2) << "\n"
         << "    range_pulse_render: " << boolToString(s.pulse_render) << "\n"
         << "    range_pulse_duration: " << doubleToString(s.pulse_duration, 2) << "\n"
         << "    range_pulse_range: " << doubleToString(s.pulse_range, 2) << "\n\n";
  const EncounterCounts& t = m_detector.totals();
  m_msgs << bar << "\nState Overall:\n"
         << bar << "\n"
         << "    Active: " << boolToString(m_active) << "\n"
         << "    Total Encounters: " << t.encounters << "\n"
         << "    Total Near Misses: " << t.near_misses << "\n"
         << "    Total Collisions: " << t.collisions << "\n\n";
  m_msgs << bar << "\nState By Vehicle:\n" << bar << "\n";
  ReportTable table({{"Vehicle", "Encounters", "Near Misses", "Collisions"}});
  for (const auto& [name, c] : m_detector.perVehicle())
    table.addRow({name, uintToString(c.encounters), uintToString(c.near_misses),
                  uintToString(c.collisions)});
  m_msgs << table.text();
  return true;
}
