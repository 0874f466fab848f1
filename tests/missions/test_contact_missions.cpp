// Missions of the contact side, headless, judged from their logs.
//
// colregs: our missions/m3_colregs (a shoreside and two vehicles linked by pShare): a head-on
// encounter in which both vehicles alter course to starboard and pass port to port, then an
// overtaking one in which the overtaken vehicle stands on and the overtaking one keeps
// clear. pMissionEval on the shoreside grades it (two encounters, no near miss, no
// collision); the test checks the COLREGS modes each helm took, the turns, the sides, the
// stand-on heading and the closest approach of each encounter (printed).
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "AngleUtils.h"
#include "CollisionDetector.h"
#include "ContactRecord.h"
#include "ContactRelation.h"
#include "MissionHarness.h"
#include "RelativeMotion.h"

using namespace mission_test;
namespace fs = std::filesystem;

namespace {

// The .alog under `dir` in the folder pLogger named with `prefix` (LOG_abe_..., XLOG_...).
std::string alogOf(const std::string& dir, const std::string& prefix) {
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().extension() == ".alog" &&
        e.path().parent_path().filename().string().rfind(prefix, 0) == 0)
      return e.path().string();
  return "";
}

// Both vehicles' states at one moment, from node reports in one log's time base.
struct Sample {
  double t = 0;
  MotionState a, b;
};

struct EncounterSeen {
  Encounter rated;  // as uFldCollisionDetect's logic rates it from these reports
  Sample closest;   // the reports nearest the closest approach
};

// The encounters between vehicles `a` and `b` in a log's NODE_REPORTs.
std::vector<EncounterSeen> encountersIn(const std::vector<LogEntry>& log, const std::string& a,
                                        const std::string& b) {
  CollisionDetector detector;
  detector.settings().encounter_range = 60;
  std::map<std::string, MotionState> latest;
  std::vector<Sample> samples;
  for (const LogEntry& e : log) {
    if (e.var != "NODE_REPORT") continue;
    const auto c = contactFromReport(e.val);
    if (!c || (c->name != a && c->name != b)) continue;
    latest[c->name] = c->motion();
    detector.handleNodeReport(e.val.substr(0, e.val.find(",TIME=")), e.time);
    detector.iterate(e.time, true);
    if (latest.size() == 2) samples.push_back({e.time, latest[a], latest[b]});
  }
  std::vector<EncounterSeen> out;
  for (const Encounter& enc : detector.encounters()) {
    EncounterSeen seen{enc, {}};
    double best = 1e9;
    for (const Sample& s : samples) {
      if (s.t < enc.time - 30 || s.t > enc.time) continue;
      const double r = rangeBetween(s.a, s.b);
      if (r < best) {
        best = r;
        seen.closest = s;
      }
    }
    out.push_back(seen);
  }
  return out;
}

// The values `var` took, in order, without repeats.
std::vector<std::string> changesOf(const std::vector<LogEntry>& log, const std::string& var) {
  std::vector<std::string> out;
  for (const LogEntry& e : log)
    if (e.var == var && (out.empty() || out.back() != e.val)) out.push_back(e.val);
  return out;
}

bool hasValue(const std::vector<std::string>& values, const std::string& v) {
  return std::find(values.begin(), values.end(), v) != values.end();
}

// The first and last log times `var` held `value` (a contiguous stretch from its first).
std::pair<double, double> spanOf(const std::vector<LogEntry>& log, const std::string& var,
                                 const std::string& value) {
  double from = -1, to = -1;
  for (const LogEntry& e : log) {
    if (e.var != var) continue;
    if (e.val == value && from < 0) from = e.time;
    if (e.val != value && from >= 0 && to < 0) to = e.time;
  }
  return {from, to < 0 ? 1e300 : to};
}

// DESIRED_HEADING turns relative to `base` between log times t0 and t1: the greatest to
// starboard and the greatest to port (both >= 0).
std::pair<double, double> turnsIn(const std::vector<LogEntry>& log, double base, double t0,
                                  double t1) {
  double star = 0, port = 0;
  for (const LogEntry& e : log) {
    if (e.var != "DESIRED_HEADING" || e.time < t0 || e.time > t1) continue;
    const double d = headingDelta(base, std::stod(e.val));
    star = std::max(star, d);
    port = std::max(port, -d);
  }
  return {star, port};
}

}  // namespace

BOOST_AUTO_TEST_CASE(colregs) {
  TempDir dir;
  runLaunch("m3_colregs", dir.path, "20", 240);
  BOOST_TEST(slurp(dir.path + "/results.txt").find("grade=pass") != std::string::npos);
  const std::string abe_log = alogOf(dir.path, "LOG_abe"), ben_log = alogOf(dir.path, "LOG_ben"),
                    shore_log = alogOf(dir.path, "XLOG_SHORESIDE");
  BOOST_REQUIRE(!abe_log.empty() && !ben_log.empty() && !shore_log.empty());
  const std::vector<std::string> vars{"COLREGS_AVOID_MODE_BEN", "COLREGS_AVOID_MODE_ABE",
                                      "DESIRED_HEADING", "IVPHELM_LIFE_EVENT", "BHV_ERROR"};
  const auto abe = readLog(abe_log, vars);
  const auto ben = readLog(ben_log, vars);
  noBehaviorErrors(abe);
  noBehaviorErrors(ben);

  // The modes each helm's COLREGS behavior took for the other vehicle.
  const auto abe_modes = changesOf(abe, "COLREGS_AVOID_MODE_BEN");
  const auto ben_modes = changesOf(ben, "COLREGS_AVOID_MODE_ABE");
  BOOST_TEST(hasValue(abe_modes, "headon"));
  BOOST_TEST(hasValue(ben_modes, "headon"));
  BOOST_TEST(hasValue(abe_modes, "standon:stern"));  // being overtaken
  BOOST_TEST((hasValue(ben_modes, "overtaking:star") || hasValue(ben_modes, "overtaking:port")));
  for (const auto* modes : {&abe_modes, &ben_modes})
    BOOST_TEST(std::count(modes->begin(), modes->end(), "complete") == 2);

  // Head-on: both alter course to starboard (abe from north, ben from south), never to port.
  const auto [abe_h0, abe_h1] = spanOf(abe, "COLREGS_AVOID_MODE_BEN", "headon");
  const auto [ben_h0, ben_h1] = spanOf(ben, "COLREGS_AVOID_MODE_ABE", "headon");
  const auto [abe_star, abe_port] = turnsIn(abe, 0, abe_h0, abe_h1);
  const auto [ben_star, ben_port] = turnsIn(ben, 180, ben_h0, ben_h1);
  BOOST_TEST(abe_star > 10, "abe's greatest starboard turn " << abe_star);
  BOOST_TEST(ben_star > 10, "ben's greatest starboard turn " << ben_star);
  BOOST_TEST(abe_port <= 5, "abe turned to port " << abe_port);
  BOOST_TEST(ben_port <= 5, "ben turned to port " << ben_port);

  // Overtaken, abe holds its course (north) while it stands on.
  const auto [so0, so1] = spanOf(abe, "COLREGS_AVOID_MODE_BEN", "standon:stern");
  const auto [so_star, so_port] = turnsIn(abe, 0, so0, std::min(so1, so0 + 30));
  BOOST_TEST(std::max(so_star, so_port) <= 10,
             "abe left its course by " << so_star << "/" << so_port);

  // The two encounters at the shoreside: head-on passed port to port, neither too close.
  const auto encounters = encountersIn(readLog(shore_log, {"NODE_REPORT"}), "abe", "ben");
  BOOST_REQUIRE_EQUAL(encounters.size(), 2u);
  for (const EncounterSeen& e : encounters)
    BOOST_TEST_MESSAGE("encounter at t=" << e.rated.time << ": closest approach " << e.rated.cpa
                                         << " m");
  const Sample& head_on = encounters[0].closest;
  BOOST_TEST(ContactRelation::between(head_on.a, head_on.b).cn_port_of_os,
             "ben passed abe on abe's starboard side");
  BOOST_TEST(ContactRelation::between(head_on.b, head_on.a).cn_port_of_os,
             "abe passed ben on ben's starboard side");
  for (const EncounterSeen& e : encounters) BOOST_TEST(e.rated.cpa > 8, "cpa " << e.rated.cpa);
}
