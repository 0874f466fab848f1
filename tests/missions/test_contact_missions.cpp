// Missions of the contact side, headless, judged from their logs.
//
// colregs: our missions/m3_colregs (a shoreside and two vehicles linked by pShare): a head-on
// encounter in which both vehicles alter course to starboard and pass port to port, then an
// overtaking one in which the overtaken vehicle stands on and the overtaking one keeps
// clear. pMissionEval on the shoreside grades it (two encounters, no near miss, no
// collision); the test checks the COLREGS modes each helm took, the turns, the sides, the
// stand-on heading and the closest approach of each encounter (printed).
//
// berta_nowhitelist: the original's Berta fleet (../shared/fixtures/missions/m2_berta) with
// its pShare white_list removed, launched and operated as the original's reference run
// (../shared/fixtures/logs/m2_berta_nowhitelist/HOW.md): the two vehicles swap loiter
// regions every 180 s and cross each other's paths; in every encounter until the RETURN_ALL
// the closest approach stays clear and each helm's pContactMgrV20 alert spawns a
// BHV_AvdColregsV22 for the other vehicle that completes after the encounter.
#include <algorithm>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "AngleUtils.h"
#include "CollisionDetector.h"
#include "ContactRecord.h"
#include "ContactRelation.h"
#include "FleetLaunch.h"
#include "MBUtils.h"
#include "MOOSGeodesy.h"
#include "MissionHarness.h"
#include "RelativeMotion.h"

using namespace mission_test;

namespace {

// Both vehicles' states at one moment, from node reports in one log's time base.
struct Sample {
  double t = 0;
  MotionState a, b;
};

struct EncounterSeen {
  Encounter rated;  // as uFldCollisionDetect's logic rates it from these reports
  Sample closest;   // the reports nearest the closest approach
};

// The encounters between vehicles `a` and `b` in a log's NODE_REPORTs up to log time `until`;
// `geodesy` places reports that carry only LAT/LON.
std::vector<EncounterSeen> encountersIn(const std::vector<LogEntry>& log, const std::string& a,
                                        const std::string& b, const CMOOSGeodesy* geodesy = nullptr,
                                        double until = 1e300) {
  CollisionDetector detector;
  detector.settings().encounter_range = 60;
  detector.setGeodesy(geodesy);
  std::map<std::string, MotionState> latest;
  std::vector<Sample> samples;
  for (const LogEntry& e : log) {
    if (e.var != "NODE_REPORT" || e.time > until) continue;
    const auto c = contactFromReport(e.val, CoordPolicy::LazyLatLon, geodesy);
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
  const std::string abe_log = findAlog(dir.path, "LOG_abe"),
                    ben_log = findAlog(dir.path, "LOG_ben"),
                    shore_log = findAlog(dir.path, "XLOG_SHORESIDE");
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
    BOOST_TEST_MESSAGE("encounter at t=" << doubleToStringX(e.rated.time, 1)
                                         << ": closest approach " << doubleToStringX(e.rated.cpa, 2)
                                         << " m");
  const Sample& head_on = encounters[0].closest;
  BOOST_TEST(ContactRelation::between(head_on.a, head_on.b).cn_port_of_os,
             "ben passed abe on abe's starboard side");
  BOOST_TEST(ContactRelation::between(head_on.b, head_on.a).cn_port_of_os,
             "abe passed ben on ben's starboard side");
  for (const EncounterSeen& e : encounters) BOOST_TEST(e.rated.cpa > 8, "cpa " << e.rated.cpa);
}

namespace {

// A spawned behavior's life in a helm's IVPHELM_LIFE_EVENTs, on the logs' common clock.
struct Life {
  double spawn = 0;
  double death = 1e300;  // still alive at the end of the log
};

std::vector<Life> livesOf(const std::vector<LogEntry>& log, double log_start,
                          const std::string& bname, const std::string& btype) {
  std::vector<Life> lives;
  for (const LogEntry& e : log) {
    if (e.var != "IVPHELM_LIFE_EVENT" || tokStringParse(e.val, "bname", ',', '=') != bname ||
        tokStringParse(e.val, "btype", ',', '=') != btype)
      continue;
    const std::string event = tokStringParse(e.val, "event", ',', '=');
    if (event == "spawn") lives.push_back({log_start + e.time});
    if (event == "death" && !lives.empty()) lives.back().death = log_start + e.time;
  }
  return lives;
}

// The shoreside log's time once it has passed `t`, polled as it grows.
void waitForShoreTime(const FleetLaunch& run, double t, double timeout_s) {
  BOOST_REQUIRE_MESSAGE(
      run.waitForLog(
          "XLOG_SHORESIDE", {"NODE_REPORT"},
          [&](const std::vector<LogEntry>& log) { return !log.empty() && log.back().time >= t; },
          timeout_s),
      "the shoreside log never reached t=" << t);
}

}  // namespace

BOOST_AUTO_TEST_CASE(berta_nowhitelist, *boost::unit_test::precondition(namespacesAvailable)) {
  const double warp = 10;  // as the reference run
  FleetLaunch run("m2_berta", "10", {"pMarineViewer"}, [](const std::string& dir) {
    const std::string plugs = dir + "/plugs.moos";
    std::string text = slurp(plugs);
    const std::string cut =
        ", white_list=DEPLOY & MOOS_MANUAL_OVERRIDE & NODE_BROKER_ACK & APPCAST_REQ";
    const auto at = text.find(cut);
    BOOST_REQUIRE_MESSAGE(at != std::string::npos, "no white_list line in plugs.moos");
    std::ofstream(plugs) << text.erase(at, cut.size());
  });
  // HOW.md: DEPLOY_ALL once both helms are parked and the shoreside hears both vehicles,
  // RETURN_ALL 600 s later, the end 800 s after the deploy.
  BOOST_REQUIRE_MESSAGE(
      run.helmState("LOG_ABE", "PARK", 60) && run.helmState("LOG_BEN", "PARK", 60),
      "the helms never parked");
  BOOST_REQUIRE_MESSAGE(run.waitForLog(
                            "XLOG_SHORESIDE", {"NODE_REPORT"},
                            [](const std::vector<LogEntry>& log) {
                              std::set<std::string> names;
                              for (const LogEntry& e : log)
                                names.insert(tokStringParse(e.val, "NAME", ',', '='));
                              return names.count("abe") && names.count("ben");
                            },
                            60),
                        "the shoreside never heard both vehicles");
  run.poke("shoreside",
           "DEPLOY_ALL=true MOOS_MANUAL_OVERRIDE_ALL=false AVOID_ALL=true RETURN_ALL=false "
           "STATION_KEEP_ALL=false");
  double deployed = 0;
  BOOST_REQUIRE(run.waitForLog(
      "XLOG_SHORESIDE", {"DEPLOY_ALL"},
      [&](const std::vector<LogEntry>& log) {
        if (!log.empty()) deployed = log.front().time;
        return !log.empty();
      },
      30));
  waitForShoreTime(run, deployed + 600, 3 * 600 / warp + 30);
  run.poke("shoreside", "RETURN_ALL=true STATION_KEEP_ALL=false");
  waitForShoreTime(run, deployed + 800, 3 * 200 / warp + 30);
  run.stop();

  const std::string abe_log = run.alog("LOG_ABE"), ben_log = run.alog("LOG_BEN"),
                    shore_log = run.alog("XLOG_SHORESIDE");
  const std::vector<std::string> vars{"IVPHELM_LIFE_EVENT", "BHV_ERROR"};
  const auto abe = readLog(abe_log, vars), ben = readLog(ben_log, vars);
  noBehaviorErrors(abe);
  noBehaviorErrors(ben);
  const auto shore = readLog(shore_log, {"NODE_REPORT", "RETURN_ALL"});
  double returned = 1e300;
  for (const LogEntry& e : shore)
    if (e.var == "RETURN_ALL" && e.val == "true") returned = std::min(returned, e.time);
  BOOST_REQUIRE(returned < 1e300);

  // The encounters up to the RETURN_ALL. (On the way home ours differ from the original's:
  // our uSimMarineV22 rejects ben's start_pos line, "x=180,y=0,heading=180, 0", so ben
  // starts, and returns, to abe's home at 0,0.)
  const double shore_start = logStart(shore_log);
  // The shoreside hears the vehicles' reports with LAT/LON only: placed by plugs.moos's origin.
  const std::string plugs = slurp(run.dir.path + "/plugs.moos");
  const auto origin = [&](const std::string& key) {
    const auto at = plugs.find(key);
    BOOST_REQUIRE(at != std::string::npos);
    return std::stod(plugs.substr(plugs.find('=', at) + 1));
  };
  CMOOSGeodesy geodesy;
  BOOST_REQUIRE(geodesy.Initialise(origin("LatOrigin"), origin("LongOrigin")));
  const auto encounters = encountersIn(shore, "abe", "ben", &geodesy, returned);
  const auto abe_lives = livesOf(abe, logStart(abe_log), "avdcol_ben", "BHV_AvdColregsV22");
  const auto ben_lives = livesOf(ben, logStart(ben_log), "avdcol_abe", "BHV_AvdColregsV22");
  // At least two crossings: the swaps at 360 s and 540 s (the one at 180 s swaps too when
  // the shore broker numbered abe first, as in the original's run; ours does in some runs).
  BOOST_TEST(encounters.size() >= 2u);
  for (const EncounterSeen& e : encounters) {
    BOOST_TEST_MESSAGE("berta encounter at shoreside t="
                       << doubleToStringX(e.closest.t, 1) << ": closest approach "
                       << doubleToStringX(e.rated.cpa, 2) << " m");
    BOOST_TEST(e.rated.cpa > 10, "closest approach " << e.rated.cpa << " m at t=" << e.closest.t);
    const double at = shore_start + e.closest.t;
    for (const auto* lives : {&abe_lives, &ben_lives}) {
      const bool covered = std::any_of(lives->begin(), lives->end(), [&](const Life& l) {
        return l.spawn < at && at < l.death && l.death < 1e300;
      });
      BOOST_TEST(covered,
                 "no BHV_AvdColregsV22 spawned before and completed after the "
                 "closest approach at t="
                     << e.closest.t);
    }
  }
  // Every COLREGS behavior spawned before the RETURN_ALL completed.
  for (const auto* lives : {&abe_lives, &ben_lives}) {
    BOOST_TEST(!lives->empty());
    for (const Life& l : *lives)
      if (l.spawn < shore_start + returned)
        BOOST_TEST(l.death < 1e300, "spawned at " << l.spawn - shore_start << " never completed");
  }
}
