// Each fixture mission our programs run, run as the original was for its reference log
// (../shared/fixtures/logs/<mission>/HOW.md: the same files, the same Run lines left out,
// the operator's pokes replayed at the same mission times after the deploy, read from the
// reference log itself), then compared with that log by alogcompare's library
// (docs/alogcompare.md). The tolerances are stated per mission below; every case prints the
// full comparison, so a failure shows the figures.
#include <algorithm>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "MissionEvents.h"
#include "MissionHarness.h"
#include "RunComparison.h"
#include "RunLog.h"

using namespace mission_test;

namespace {

// How the reference run was made and when it was stopped.
struct Replay {
  std::string mission;
  std::string warp = "20";
  std::vector<std::string> left_out = {"pMarineViewer"};
  // The run ends at the first post of `stop` after the last poke (made by the mission, not
  // the operator), or `stop_after` MOOS s after the deploy.
  std::optional<EventSpec> stop;
  double stop_after = 0;
  // Posts of the reference's own apps replayed as pokes (the app itself left out), where the
  // app posts at random times: Delta's uTimerScript waits 20 to 120 s (delay_start) before
  // its GPS_UPDATE_RECEIVED, and whether that falls within the 60 s at the surface changes
  // the rest of the mission.
  std::vector<std::pair<std::string, std::string>> replayed;  // (app, variable)
  // Pokes made on the clock whose moment matters to the mission: a poke of the first
  // variable is made at the same point of the mission as the reference's, that is as long
  // after the last change of the second variable (see operatorPokes); others at the same
  // time after the deploy, as HOW.md made them.
  std::map<std::string, std::string> anchors;
};

// The operator's pokes in a log: uPokeDB's posts (and those of `replayed`), one poke per
// moment (posts less than a second apart are one uPokeDB call), timed from the first.
// A poke of a variable in `anchors` is also tied to the last change of its anchor variable
// before it (the `occurrence`-th change to that value): the replay pokes that long after the
// same point of the mission, so that a poke made on the clock lands in the same situation
// however far the runs have drifted apart by then (Delta's RETURN came 5 s after the
// survey's fourth pass at waypoint 2; its GPS fix 10.5 s into the first stay at the surface).
struct Poke {
  double after = 0;
  std::vector<std::string> pairs;
  std::optional<MissionEvent> anchor;
  int occurrence = 0;
};

std::vector<Poke> operatorPokes(const RunLog& log, const Replay& r, double align) {
  std::vector<Poke> out;
  double first = 0, last = -1e9;
  for (const LogPost& p : log.posts()) {
    bool replay = p.app == "uPokeDB";
    for (const auto& [app, var] : r.replayed) replay = replay || (p.app == app && p.var == var);
    if (!replay) continue;
    if (out.empty()) first = p.time;
    if (p.time - last > 1) out.push_back({p.time - first, {}, std::nullopt, 0});
    out.back().pairs.push_back(p.var + "=" + p.value);
    last = p.time;
  }
  BOOST_REQUIRE_MESSAGE(!out.empty(), "no uPokeDB posts in " << log.path());
  for (size_t i = 1; i < out.size(); ++i) {
    const std::string var = out[i].pairs[0].substr(0, out[i].pairs[0].find('='));
    const auto a = r.anchors.find(var);
    if (a == r.anchors.end()) continue;
    NamePatternList anchor_var;
    anchor_var.add(a->second);
    std::map<std::string, int> seen;
    for (const MissionEvent& e : missionEvents(log, anchor_var, EventWindow{align, 1e300})) {
      if (e.time >= out[i].after - 0.05) break;
      out[i].anchor = e;
      out[i].occurrence = ++seen[e.value];
    }
  }
  return out;
}

// What the test's connection to our DB sees: the MOOS time the DB stamps on what it
// forwards, and each mission event (change of value of the watched variables) since the
// deploy, counted.
struct Watch {
  double now = 0;
  double since = 1e300;  // events count from the deploy on
  std::map<std::string, std::string> last;
  std::map<std::string, std::vector<double>> events;  // "var=value" -> times
  void take(const CMOOSMsg& m) {
    now = std::max(now, m.GetTime());
    auto it = last.find(m.GetKey());
    if (it == last.end()) return;  // not a watched variable
    const std::string value = m.GetAsString();
    const ValueTolerance exact;
    if (!it->second.empty() && exact.valuesMatch(it->second, value)) return;
    it->second = value;
    if (m.GetTime() >= since) events[m.GetKey() + "=" + value].push_back(m.GetTime());
  }
  // The time of the n-th change of `var` to `value` since the deploy, if seen.
  std::optional<double> occurrence(const std::string& var, const std::string& value, int n) {
    const ValueTolerance exact;
    int count = 0;
    std::vector<double> times;
    for (const auto& [key, at] : events) {
      const auto eq = key.find('=');
      if (key.substr(0, eq) != var || !exact.valuesMatch(key.substr(eq + 1), value)) continue;
      times.insert(times.end(), at.begin(), at.end());
    }
    std::sort(times.begin(), times.end());
    count = static_cast<int>(times.size());
    if (count < n) return std::nullopt;
    return times[n - 1];
  }
};

// Runs `r` as the reference was run and returns our log's path (in `run`'s folder).
std::string replay(const Replay& r, const std::vector<Poke>& pokes,
                   const std::vector<std::string>& event_vars, FixtureRun& run) {
  auto& op = *run.op;
  Watch watch;
  for (const std::string& v : event_vars) {
    watch.last[v] = "";
    op.registerVar(v);
  }
  op.registerVar("IVPHELM_STATE");
  op.registerVar("NAV_X");
  op.registerVar("DB_TIME");
  if (r.stop) op.registerVar(r.stop->var);
  auto watching = [&](const std::function<bool(const CMOOSMsg&)>& done) {
    return [&watch, done](const CMOOSMsg& m) {
      watch.take(m);
      return done(m);
    };
  };
  BOOST_REQUIRE_MESSAGE(waitFor(op, watching([](const CMOOSMsg& m) {
                                  return m.GetKey() == "IVPHELM_STATE" &&
                                         (m.GetString() == "PARK" || m.GetString() == "DRIVE");
                                }),
                                60),
                        "the helm never came up");
  const std::string first_var = pokes[0].pairs[0].substr(0, pokes[0].pairs[0].find('='));
  op.registerVar(first_var);
  const double before = watch.now;
  poke(run.launched(), pokes[0].pairs);
  double deployed = 0;
  BOOST_REQUIRE(waitFor(op, watching([&](const CMOOSMsg& m) {
                          if (m.GetKey() == first_var && m.GetSource() == "uPokeDB") {
                            deployed = m.GetTime();
                            watch.since = deployed;
                          }
                          return deployed > 0;
                        }),
                        30));
  auto waitUntil = [&](double moos_time) {
    return waitFor(op, watching([&](const CMOOSMsg&) { return watch.now >= moos_time; }), 1200);
  };
  // uPokeDB takes a moment to start and connect (at warp 20 a second or so of MOOS time):
  // the later pokes start that much earlier, to land when the reference's did.
  const double latency = std::max(0.0, deployed - before);
  for (size_t i = 1; i < pokes.size(); ++i) {
    const Poke& p = pokes[i];
    double at = deployed + p.after;
    if (p.anchor) {
      std::optional<double> seen;
      BOOST_REQUIRE_MESSAGE(waitFor(op, watching([&](const CMOOSMsg&) {
                                      seen = watch.occurrence(p.anchor->var, p.anchor->value,
                                                              p.occurrence);
                                      return seen.has_value();
                                    }),
                                    1200),
                            "the run never reached the point of the reference's poke: "
                                << p.anchor->var << "=" << p.anchor->value << " #" << p.occurrence);
      at = *seen + (p.after - p.anchor->time);
    }
    BOOST_REQUIRE(waitUntil(at - latency));
    poke(run.launched(), p.pairs);
  }
  const double last_poke = watch.now;
  if (r.stop) {
    BOOST_REQUIRE_MESSAGE(waitFor(op, watching([&](const CMOOSMsg& m) {
                                    return m.GetKey() == r.stop->var &&
                                           m.GetAsString() == r.stop->value &&
                                           m.GetSource() != "uPokeDB" && m.GetTime() > last_poke;
                                  }),
                                  1200),
                          "the run never posted " << r.stop->text());
  }
  if (r.stop_after > 0) BOOST_REQUIRE(waitUntil(deployed + r.stop_after));
  BOOST_REQUIRE(waitUntil(watch.now + 3));  // the end of that moment's iterations
  run.finish({});
  const std::string alog = findAlog(run.dir.path);
  BOOST_REQUIRE(!alog.empty());
  return alog;
}

// Runs the mission, compares our log (B) with the reference (A) and checks every
// tolerance held. Returns the comparison for mission-specific checks.
CompareReport runAndCompare(const Replay& r, const CompareOptions& options, RunLog& ours,
                            RunLog& reference) {
  TempDir ref_dir;  // apart from the run's folder, whose one .alog is ours
  const std::string ref_path = referenceAlog(r.mission, ref_dir.path);
  NamePatternList keep = options.wanted();
  for (const char* var : {"NAV_DEPTH", "PENDING_SURFACE", "TIME_AT_SURFACE"})
    keep.add(var);  // for the cases' own checks
  NamePatternList all;
  all.add("*");  // the reference's pokes may be of any variable
  std::string error;
  BOOST_REQUIRE_MESSAGE(reference.read(ref_path, all, error), error);
  const auto align = reference.firstPost(options.align.var, options.align.value);
  BOOST_REQUIRE(align);
  const std::vector<Poke> pokes = operatorPokes(reference, r, *align);
  std::vector<std::string> watched;
  for (const auto& [poked, anchor] : r.anchors) watched.push_back(anchor);
  FixtureRun run(r.mission, r.warp, r.left_out);
  const std::string our_path = replay(r, pokes, watched, run);
  BOOST_REQUIRE_MESSAGE(ours.read(our_path, keep, error), error);
  const CompareReport report = compareRuns(reference, ours, options);
  std::ostringstream text;
  printReport(text, report, options);
  BOOST_TEST_MESSAGE(text.str());
  BOOST_CHECK_MESSAGE(report.ok(), r.mission << " differs from the original's reference run:\n"
                                             << text.str());
  return report;
}

// What every case holds ours to: events in the same order, their times within 2 s + 3 % of
// the mission time, and (by default) paths within 5 m.
CompareOptions tightOptions() {
  CompareOptions o;
  o.time_abs = 2;
  o.time_pct = 3;
  o.order_slack = 0.5;
  o.track_tol = 5;
  return o;
}

// When the log's NAV_DEPTH first reaches `depth`, in seconds after `align` (-1: never).
double timeToDepth(const RunLog& log, double align, double depth) {
  for (const LogPost& p : log.posts())
    if (p.var == "NAV_DEPTH" && p.time >= align && std::atof(p.value.c_str()) >= depth)
      return p.time - align;
  return -1;
}

// The mean of the log's NAV_DEPTH posts between `from` and `to` seconds after `align`.
double meanDepth(const RunLog& log, double align, double from, double to) {
  double sum = 0;
  int n = 0;
  for (const LogPost& p : log.posts()) {
    if (p.var != "NAV_DEPTH" || p.time < align + from || p.time > align + to) continue;
    sum += std::atof(p.value.c_str());
    ++n;
  }
  return n > 0 ? sum / n : -1;
}

}  // namespace

// Alpha (HOW.md: DEPLOY, MOOS_MANUAL_OVERRIDE, RETURN poked after PARK; stopped at
// MISSION=complete): the survey's five waypoints and the return, with every flag of
// alpha.bhv, its values and the efficiency reports.
BOOST_AUTO_TEST_CASE(alpha) {
  Replay r;
  r.mission = "s1_alpha";
  r.stop = EventSpec{"MISSION", "complete"};
  CompareOptions o = tightOptions();
  o.event_vars = {"DEPLOY",
                  "RETURN",
                  "MISSION",
                  "WPT_INDEX",
                  "CYCLE_INDEX",
                  "PREV",
                  "NEXT",
                  "TEST",
                  "CINFO",
                  "SUMMARY",
                  "CRUISE_SPD",
                  "INFO",
                  "WPT_EFF_DIST_ALL",
                  "WPT_EFF_DIST_LEG"};
  o.end = EventSpec{"MISSION", "complete"};
  o.value_tol.abs = 1;  // positions in CINFO, seconds in SUMMARY
  o.var_value_tol["WPT_EFF_DIST_ALL"].abs = 0.02;
  o.var_value_tol["WPT_EFF_DIST_LEG"].abs = 0.02;
  o.var_value_tol["SUMMARY"].pct = 1;
  o.track_tol = 3;
  o.presence = {"WPT_*",  "PREV",    "NEXT",  "TEST",       "OSPOS",
                "CINFO",  "SUMMARY", "INFO",  "CRUISE_SPD", "RETURN",
                "DEPLOY", "MISSION", "NAV_*", "DESIRED_*",  "VIEW_*"};
  RunLog ours, reference;
  runAndCompare(r, o, ours, reference);
}

// Bravo (HOW.md: uSimCurrent's Run line removed as well; stopped at the return's
// DEPLOY=false): the five-point survey and the way home.
BOOST_AUTO_TEST_CASE(bravo) {
  Replay r;
  r.mission = "s2_bravo";
  r.left_out = {"pMarineViewer", "uSimCurrent"};
  r.stop = EventSpec{"DEPLOY", "false"};
  CompareOptions o = tightOptions();
  o.event_vars = {"DEPLOY", "RETURN", "MODE", "WPT_INDEX", "CYCLE_INDEX"};
  o.end = EventSpec{"DEPLOY", "false"};
  o.presence = {"WPT_*", "RETURN", "DEPLOY", "MODE", "NAV_*", "DESIRED_*"};
  RunLog ours, reference;
  runAndCompare(r, o, ours, reference);
}

// Charlie (HOW.md: RETURN poked 400 s after the deploy, stopped 700 s after it; here 550 s,
// well into the station keeping): loiter, return, station keeping at (15,0).
BOOST_AUTO_TEST_CASE(charlie) {
  Replay r;
  r.mission = "s3_charlie";
  r.stop_after = 550;
  CompareOptions o = tightOptions();
  o.event_vars = {"DEPLOY", "RETURN", "STATION_KEEP", "MODE", "LOITER_INDEX", "LOITER_MODE"};
  o.end = EventSpec{"STATION_KEEP", "true"};
  // Into the station keeping, up to the turn back to the point: the vehicle coasts past it
  // heading 350 and is then asked to head 170, so which way it turns hangs on a tenth of a
  // degree (the original's error came out +179.9, ours -179.7 in one run).
  o.end_margin = 15;
  o.presence = {"RETURN", "DEPLOY", "STATION_KEEP", "MODE", "LOITER_*", "NAV_*", "DESIRED_*"};
  RunLog ours, reference;
  const CompareReport report = runAndCompare(r, o, ours, reference);
  if (!report.aligned) return;
  // The next minute of station keeping: ours coasts past the point and comes back as far as
  // the original did, give or take 5 m (which way it turns back decides a few metres).
  auto strayed = [](const RunLog& log, double arrival) {
    const auto t = trackOf(log, "NAV_X", "NAV_Y", 0, arrival, arrival + 60);
    double worst = 0;
    for (const TrackPoint& p : t) worst = std::max(worst, std::hypot(p.x - t[0].x, p.y - t[0].y));
    return worst;
  };
  const double theirs = strayed(reference, report.window_a.end - o.end_margin);
  const double mine = strayed(ours, report.window_b.end - o.end_margin);
  BOOST_TEST_MESSAGE("station keeping: farthest from the arrival point in a minute: original "
                     << theirs << " m, ours " << mine << " m");
  BOOST_CHECK_MESSAGE(std::fabs(mine - theirs) <= 5,
                      "station keeping strayed " << mine << " m, the original " << theirs << " m");
}

// Delta (HOW.md: SURVEY poked 300 s and RETURN 600 s after the deploy; stopped at the
// return's DEPLOY=false): a UUV loitering under its 7 m ceiling with periodic surfacing,
// the bow-tie survey, home. Its depth is held to the original's too.
BOOST_AUTO_TEST_CASE(delta) {
  Replay r;
  r.mission = "s4_delta";
  // At warp 10, as the reference: its elevator's limit cycle (the PID at 20 Hz, the sim at
  // 10 Hz) follows our apps' scheduling, which at warp 20 on two cores is too irregular.
  r.warp = "10";
  r.stop = EventSpec{"DEPLOY", "false"};
  r.left_out = {"pMarineViewer", "uTimerScript"};
  r.replayed = {{"uTimerScript", "GPS_UPDATE_RECEIVED"}};
  r.anchors = {{"GPS_UPDATE_RECEIVED", "TIME_AT_SURFACE"}, {"RETURN", "WPT_INDEX"}};
  CompareOptions o = tightOptions();
  // (GPS_UPDATE_RECEIVED is replayed at the surfacing: its time is the surfacing's, checked
  // below on its own.)
  o.event_vars = {"DEPLOY", "SURVEY", "RETURN", "MODE", "WPT_INDEX", "CYCLE_INDEX"};
  o.end = EventSpec{"DEPLOY", "false"};
  o.presence = {"WPT_*", "SURVEY",    "RETURN",          "DEPLOY",          "MODE",
                "NAV_*", "DESIRED_*", "PENDING_SURFACE", "TIME_AT_SURFACE", "GPS_UPDATE_RECEIVED"};
  RunLog ours, reference;
  const CompareReport report = runAndCompare(r, o, ours, reference);
  if (!report.aligned) return;
  // The dive to the 7 m ceiling and the depth held there, against the original's: 6 m
  // reached within 8 s of the original's 25 s (ours dives faster, in 19 to 25 s: its
  // elevator limit cycle centres nearer the full 15 degrees, docs/vehicle-sim.md), and the
  // mean depth of the loiter before the first surfacing within 0.6 m of the original's
  // (ours, 18 runs on their own: 6.90 to 7.38 m against its 6.97 m).
  const double theirs_6m = timeToDepth(reference, report.window_a.align, 6);
  const double mine_6m = timeToDepth(ours, report.window_b.align, 6);
  const double theirs_mean = meanDepth(reference, report.window_a.align, 40, 110);
  const double mine_mean = meanDepth(ours, report.window_b.align, 40, 110);
  BOOST_TEST_MESSAGE("6 m reached " << theirs_6m << " s after the deploy by the original, "
                                    << mine_6m << " s by ours; mean depth 40-110 s: original "
                                    << theirs_mean << " m, ours " << mine_mean << " m");
  BOOST_CHECK_MESSAGE(mine_6m > 0 && std::fabs(mine_6m - theirs_6m) <= 8,
                      "6 m reached after " << mine_6m << " s, the original " << theirs_6m);
  BOOST_CHECK_MESSAGE(std::fabs(mine_mean - theirs_mean) <= 0.6,
                      "mean depth " << mine_mean << " m, the original " << theirs_mean);
  // The first periodic surfacing (period 120 s, up at 1 m/s from 7 m): the ascent begins
  // when the period is up, within a second of the original's 119.9 s after the deploy; the
  // vehicle is at the surface within 20 s of the original's 145.5 s. The climb rides the
  // same elevator limit cycle, slamming between -13 and +13 in the original's log as in
  // ours, and its length scatters: ours took 22 to 40 s in 20 runs (the surface at 141.8 to
  // 159.6 s), the original's one run 25.7 s.
  // When `var` first satisfies `holds` after the deploy, in seconds after it.
  auto first = [](const RunLog& log, double align, const std::string& var,
                  const std::function<bool(double)>& holds) {
    for (const LogPost& p : log.posts())
      if (p.var == var && p.time > align && holds(std::atof(p.value.c_str())))
        return p.time - align;
    return -1.0;
  };
  auto up = [](double pending) { return pending <= 0; };
  auto there = [](double secs_at_surface) { return secs_at_surface >= 1; };
  const double theirs_ascent = first(reference, report.window_a.align, "PENDING_SURFACE", up);
  const double mine_ascent = first(ours, report.window_b.align, "PENDING_SURFACE", up);
  const double theirs_up = first(reference, report.window_a.align, "TIME_AT_SURFACE", there);
  const double mine_up = first(ours, report.window_b.align, "TIME_AT_SURFACE", there);
  BOOST_TEST_MESSAGE("the ascent begins " << theirs_ascent << " s after the deploy (original), "
                                          << mine_ascent << " s (ours); at the surface "
                                          << theirs_up << " s (original), " << mine_up
                                          << " s (ours)");
  BOOST_CHECK_MESSAGE(mine_ascent > 0 && std::fabs(mine_ascent - theirs_ascent) <= 1,
                      "the ascent began after " << mine_ascent << " s, the original "
                                                << theirs_ascent);
  BOOST_CHECK_MESSAGE(mine_up > 0 && std::fabs(mine_up - theirs_up) <= 20,
                      "at the surface after " << mine_up << " s, the original " << theirs_up);
}
