// Behavior spawning and the standby helm end to end, on the original's fixture missions
// with only the viewer's Run line left out: Echo (guide ch. 19: a cloned BearingLine,
// behaviors spawned by a mouse click and by uTimerScript, updates to all or one of them)
// and Kilo (ch. 20: pHelmIvP_Standby taking over a hung and a crashed primary, with the
// take-over timed against the original's reference logs s11_kilo_hang and s11_kilo_crash).
#include <algorithm>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "AlogReader.h"
#include "MBUtils.h"
#include "MissionHarness.h"
#include "XYFormatUtils.h"

using namespace mission_test;
namespace fs = std::filesystem;

namespace {

// One log entry with its source split: "pHelmIvP:386:bng-line-B0" is app pHelmIvP, behavior
// bng-line-B0 (the helm's source-aux names the posting behavior last).
struct Post {
  double time = 0;
  std::string var;
  std::string app;
  std::string bhv;
  std::string val;
};

std::vector<Post> readPosts(const std::string& alog, const std::set<std::string>& vars) {
  AlogReader reader;
  BOOST_REQUIRE_MESSAGE(reader.open(alog), reader.error());
  std::vector<Post> posts;
  AlogEntry e;
  while (reader.nextEntry(e)) {
    if (!vars.count(std::string(e.var))) continue;
    const std::string src(e.src);
    const size_t colon = src.rfind(':');
    posts.push_back(Post{e.timestamp, std::string(e.var), std::string(sourceApp(e.src)),
                         colon == std::string::npos ? "" : src.substr(colon + 1),
                         std::string(trimmedValue(e))});
  }
  std::stable_sort(posts.begin(), posts.end(),
                   [](const Post& a, const Post& b) { return a.time < b.time; });
  return posts;
}

// The run's log: Echo starts pLogger twice and the second one logs next to nothing.
std::string largestAlog(const std::string& dir) {
  std::string best;
  uintmax_t size = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.path().extension() != ".alog" || e.file_size() < size) continue;
    size = e.file_size();
    best = e.path().string();
  }
  BOOST_REQUIRE_MESSAGE(!best.empty(), "no .alog in " << dir);
  return best;
}

// Ends a run: pAntler stops every app and pLogger closes its file.
std::string stopRun(FixtureRun& run) {
  run.op.reset();
  run.antler->stop(15, 15);
  return largestAlog(run.dir.path);
}

// The value of `key` in "a=1 # key=v # ..." (uTimerScript's and the viewer's updates).
std::string updateField(const std::string& update, const std::string& key) {
  for (const auto& part : parseString(update, '#')) {
    std::string value = part;
    if (tolower(biteStringX(value, '=')) == key) return value;
  }
  return "";
}

struct Line {
  Point from, to;
  bool active = true;
};
std::optional<Line> parseLine(const std::string& spec) {
  const XYSegList seg = string_to_seglist(spec);
  if (seg.size() != 2) return std::nullopt;
  return Line{{seg.get_vx(0), seg.get_vy(0)},
              {seg.get_vx(1), seg.get_vy(1)},
              spec.find("active=false") == std::string::npos};
}

// A line line_pct percent of the way from its start toward `target`, to the 0.1 m the
// behavior posts.
bool reachesPct(const Line& l, Point target, double pct) {
  const Point want{l.from.x + pct / 100 * (target.x - l.from.x),
                   l.from.y + pct / 100 * (target.y - l.from.y)};
  return dist(l.to, want) <= 0.15;
}

bool isLineOf(const CMOOSMsg& m, const std::string& bhv, const std::function<bool(Line)>& ok) {
  if (m.GetKey() != "VIEW_SEGLIST" || !strEnds(m.GetString(), "_" + bhv)) return false;
  const auto line = parseLine(m.GetString());
  return line && ok(*line);
}

}  // namespace

// Echo (guide ch. 19). The clone bng-line- runs from helm start-up while surveying; a click
// at (-5,-58) spawns bng-line-5--58; AUTO_SPAWN makes uTimerScript post name=B<n> with a
// random bearing point and duration, spawning bng-line-B<n> (the template's name extended,
// as the original's log shows), each dying after its duration; an update without a name
// reaches every instance, one with a name only that one; idle lines go inactive.
BOOST_AUTO_TEST_CASE(echo) {
  FixtureRun run("s5_echo", "20");
  // echo.bhv initializes MOOS_MANUAL_OVERRIDE=false: the helm drives at once, never parks.
  BOOST_REQUIRE_MESSAGE(run.waitForValue("IVPHELM_STATE", "DRIVE", 30), "the helm never drove");
  poke(run.launched(), {"DEPLOY=true", "MOOS_MANUAL_OVERRIDE=false", "RETURN=false"});
  BOOST_REQUIRE_MESSAGE(run.waitForValue("IVPHELM_MODE", "ACTIVE:SURVEYING", 30),
                        "the survey never started");
  // The viewer's left_context[bng_point] for a click at (-5,-58).
  poke(run.launched(), {"BEARING_POINT=name=bng-line-5--58 # bearing_point=-5,-58"});

  run.op->registerVar("IVPHELM_BHV_CNT");
  auto count_is = [&](auto pred, double timeout_s) {
    return waitFor(
        *run.op,
        [&](const CMOOSMsg& m) { return m.GetKey() == "IVPHELM_BHV_CNT" && pred(m.GetDouble()); },
        timeout_s);
  };
  BOOST_REQUIRE_MESSAGE(count_is([](double n) { return n == 4; }, 20), "the click spawned nothing");
  poke(run.launched(), {"AUTO_SPAWN=true"});
  BOOST_REQUIRE_MESSAGE(count_is([](double n) { return n >= 8; }, 30),
                        "uTimerScript's bearing points spawned fewer than 4 behaviors");
  poke(run.launched(), {"AUTO_SPAWN=false"});
  // Their durations are 25-50 s: all die, the click's (no duration) and the others remain.
  BOOST_REQUIRE_MESSAGE(count_is([](double n) { return n == 4; }, 30),
                        "the spawned behaviors never all died");

  run.op->registerVar("VIEW_SEGLIST");
  poke(run.launched(), {"BEARING_POINT=line_pct=100"});
  for (const auto& [bhv, point] : std::vector<std::pair<std::string, Point>>{
           {"bng-line-", {100, -100}}, {"bng-line-5--58", {-5, -58}}}) {
    const Point p = point;
    BOOST_CHECK_MESSAGE(waitFor(
                            *run.op,
                            [&](const CMOOSMsg& m) {
                              return isLineOf(m, bhv, [&](Line l) { return dist(l.to, p) <= 0.1; });
                            },
                            20),
                        "line_pct=100 without a name never reached " << bhv);
  }
  poke(run.launched(), {"BEARING_POINT=name=bng-line- # line_pct=0"});
  BOOST_CHECK_MESSAGE(waitFor(
                          *run.op,
                          [&](const CMOOSMsg& m) {
                            return isLineOf(m, "bng-line-",
                                            [](Line l) { return dist(l.from, l.to) == 0; });
                          },
                          20),
                      "name=bng-line- # line_pct=0 never shortened bng-line-'s line");

  poke(run.launched(), {"RETURN=true"});
  BOOST_REQUIRE_MESSAGE(run.waitForValue("DEPLOY", "false", 60), "the vehicle never got home");
  const auto log = readPosts(stopRun(run), {"IVPHELM_LIFE_EVENT", "BEARING_POINT", "VIEW_SEGLIST",
                                            "IVPHELM_BHV_CNT_EVER", "BHV_ERROR", "IVPHELM_MODE"});

  // Life events by behavior, at the helm's own time ("iter=0,time=98.38, bname=...").
  std::map<std::string, double> spawned, died;
  std::map<std::string, std::string> seeds;
  for (const Post& p : log) {
    if (p.var == "BHV_ERROR") BOOST_ERROR("BHV_ERROR: " << p.val);
    if (p.var != "IVPHELM_LIFE_EVENT") continue;
    std::string rest = p.val.substr(p.val.find("bname=") + 6);
    const std::string name = biteString(rest, ',');
    std::string time = p.val.substr(p.val.find("time=") + 5);
    const double t = std::stod(biteString(time, ','));
    if (p.val.find("event=death") != std::string::npos) died[name] = t;
    if (p.val.find("event=spawn") != std::string::npos) {
      spawned[name] = t;
      seeds[name] = p.val.substr(p.val.find("seed=") + 5);
    }
  }
  BOOST_CHECK_NE(seeds["bng-line-"].find("helm_startup"), std::string::npos);
  BOOST_CHECK_NE(seeds["bng-line-5--58"].find("bearing_point=-5,-58"), std::string::npos);
  BOOST_CHECK(!died.count("bng-line-") && !died.count("bng-line-5--58"));

  // Each of uTimerScript's posts spawned bng-line-B<n>, which died after its duration
  // (measured from its spawn, when it first ran; the original's B2: 27.218 s, 27.40 s).
  std::map<std::string, Point> bearing;
  size_t timer_spawns = 0;
  for (const Post& p : log) {
    if (p.var != "BEARING_POINT" || p.app != "uTimerScript") continue;
    ++timer_spawns;
    const std::string name = "bng-line-" + updateField(p.val, "name");
    const double duration = std::stod(updateField(p.val, "duration"));
    bearing[name] = parsePoint(updateField(p.val, "bearing_point"));
    BOOST_REQUIRE_MESSAGE(spawned.count(name) && died.count(name), name << " never lived");
    const double lived = died[name] - spawned[name];
    BOOST_CHECK_MESSAGE(lived >= duration && lived <= duration + 0.6,
                        name << " lived " << lived << " s for a duration of " << duration);
  }
  BOOST_TEST_MESSAGE("echo: " << timer_spawns << " behaviors spawned by uTimerScript, each "
                              << "dying after its duration");
  BOOST_CHECK_GE(timer_spawns, 4u);
  double ever = 0;
  for (const Post& p : log)
    if (p.var == "IVPHELM_BHV_CNT_EVER") ever = std::stod(p.val);
  BOOST_CHECK_EQUAL(ever, 4.0 + static_cast<double>(timer_spawns));

  // The lines: the clone's first one half way to (100,-100), the click's half way to
  // (-5,-58), the timer's whole way (line_pct=100 in their updates); the last ones of the
  // two survivors inactive once the vehicle returns.
  std::map<std::string, Line> first, last;
  for (const Post& p : log) {
    if (p.var != "VIEW_SEGLIST" || p.bhv.empty()) continue;
    const auto line = parseLine(p.val);
    if (!line) continue;
    if (line->active && !first.count(p.bhv)) first[p.bhv] = *line;
    last[p.bhv] = *line;
  }
  BOOST_REQUIRE(first.count("bng-line-") && first.count("bng-line-5--58"));
  BOOST_CHECK(reachesPct(first["bng-line-"], {100, -100}, 50));
  BOOST_CHECK(reachesPct(first["bng-line-5--58"], {-5, -58}, 50));
  for (const auto& [name, point] : bearing) {
    BOOST_REQUIRE_MESSAGE(first.count(name), name << " drew no line");
    BOOST_CHECK_MESSAGE(reachesPct(first[name], point, 100), name << " misses its point");
  }
  BOOST_CHECK(!last["bng-line-"].active);
  BOOST_CHECK(!last["bng-line-5--58"].active);
}

namespace {

// What a Kilo run's log says about the two helms, in mission seconds.
struct Takeover {
  double primary_drive = -1;  // the primary's first DRIVE
  double last_beat = -1;      // its last heartbeat before the standby drove
  double standby_drive = -1;  // the standby's first DRIVE+
  double disabled = -1;       // the primary's DISABLED, if it came back
  bool primary_after_disabled = false;
};

Takeover takeover(const std::vector<Post>& log) {
  Takeover t;
  for (const Post& p : log) {
    if (p.var != "IVPHELM_STATE") continue;
    if (p.app == "pHelmIvP_Standby" && p.val == "DRIVE+" && t.standby_drive < 0)
      t.standby_drive = p.time;
    if (p.app != "pHelmIvP") continue;
    if (p.val == "DRIVE" && t.primary_drive < 0) t.primary_drive = p.time;
    if (t.standby_drive < 0) t.last_beat = p.time;
    if (t.disabled >= 0) t.primary_after_disabled = true;
    if (p.val == "DISABLED" && t.disabled < 0) t.disabled = p.time;
  }
  return t;
}

std::string referenceLog(const std::string& name) {
  const fs::path dir = fs::path(env("MOOSIVP_SHARED")) / "fixtures" / "logs" / name;
  for (const auto& e : fs::directory_iterator(dir))
    if (strEnds(e.path().string(), ".alog.gz")) return e.path().string();
  BOOST_FAIL("no reference log in " << dir);
  return "";
}

const char* const kKiloWarp = "10";

const std::set<std::string> kKiloVars = {
    "IVPHELM_STATE", "IVPHELM_ALLSTOP", "IVPHELM_LIFE_EVENT", "DEPLOY",         "MODE", "NAV_X",
    "NAV_Y",         "BHV_ERROR",       "PROC_WATCH_EVENT",   "DESIRED_HEADING"};

// Kilo at warp 10, as the reference runs: deployed, the primary fails when test_failure's 120 s run
// out, the standby takes over and brings the vehicle home (its endflag DEPLOY=false). `crash` makes
// the edit the reference run made (failure_type = crash).
std::vector<Post> runKilo(bool crash) {
  FixtureRun run("s11_kilo", kKiloWarp);
  if (crash) {
    const std::string bhv = run.dir.path + "/kilo.bhv";
    std::string text = slurp(bhv);
    const std::string from = "failure_type = burn,3";
    BOOST_REQUIRE(text.find(from) != std::string::npos);
    text.replace(text.find(from), from.size(), "failure_type = crash");
    std::ofstream(bhv) << text;
  }
  run.deploy();
  BOOST_REQUIRE_MESSAGE(run.waitForValue("IVPHELM_STATE", "DRIVE+", 60),
                        "the standby helm never took over");
  if (!crash)
    BOOST_REQUIRE_MESSAGE(run.waitForValue("IVPHELM_STATE", "DISABLED", 30),
                          "the hung primary never came back to concede");
  BOOST_REQUIRE_MESSAGE(run.waitForValue("DEPLOY", "false", 60),
                        "the standby's return never ended");
  return readPosts(stopRun(run), kKiloVars);
}

// What both failure modes share: the failure 120 s into the primary's drive, the standby
// driving 2 s (its `standby = 2`) after the primary's last heartbeat, as in the original's
// reference run (and the guide's "about two seconds later"), with the standby's own return
// mission, home.
void checkTakeover(const std::vector<Post>& log, const std::string& reference,
                   double ref_gap_expected) {
  const Takeover ours = takeover(log);
  const Takeover ref = takeover(readPosts(referenceLog(reference), {"IVPHELM_STATE"}));
  BOOST_REQUIRE(ours.primary_drive > 0 && ours.standby_drive > 0);
  BOOST_REQUIRE(ref.primary_drive > 0 && ref.standby_drive > 0);
  const double gap = ours.standby_drive - ours.last_beat;
  const double ref_gap = ref.standby_drive - ref.last_beat;
  BOOST_TEST_MESSAGE(reference << ": take-over " << gap << " s after the primary's last "
                               << "heartbeat (original " << ref_gap << " s); failure "
                               << ours.last_beat - ours.primary_drive << " s into the drive "
                               << "(original " << ref.last_beat - ref.primary_drive << " s)");
  BOOST_CHECK_CLOSE(ref_gap, ref_gap_expected, 1.0);
  // More than the 2 s threshold, by at most a few 0.25 s iterations.
  BOOST_CHECK_MESSAGE(gap > 2.0 && gap < 2.8, "take-over " << gap << " s after the last beat");
  BOOST_CHECK_MESSAGE(std::fabs(gap - ref_gap) < 0.6, "ours " << gap << ", original " << ref_gap);
  const double fail_at = ours.last_beat - ours.primary_drive;
  BOOST_CHECK_MESSAGE(fail_at > 119 && fail_at < 121.5, "failed " << fail_at << " s in");
  BOOST_CHECK_MESSAGE(std::fabs(fail_at - (ref.last_beat - ref.primary_drive)) < 1.0,
                      "failed " << fail_at << " s in");

  bool spawned = false, mode = false, home_flag = false, standby_steered_early = false;
  for (const Post& p : log) {
    if (p.var == "BHV_ERROR") BOOST_ERROR("BHV_ERROR: " << p.val);
    if (p.app != "pHelmIvP_Standby") continue;
    if (p.var == "DESIRED_HEADING" && p.time < ours.standby_drive) standby_steered_early = true;
    if (p.var == "IVPHELM_LIFE_EVENT" && p.val.find("bname=waypt_return") != std::string::npos &&
        p.val.find("seed=helm_startup") != std::string::npos)
      spawned = true;
    if (p.var == "MODE" && p.val == "ACTIVE:EMERGENCY_RETURN") mode = true;
    if (p.var == "DEPLOY" && p.val == "false") home_flag = true;
  }
  BOOST_CHECK(!standby_steered_early);
  BOOST_CHECK(spawned && mode && home_flag);
  std::vector<LogEntry> nav;
  for (const Post& p : log)
    if (p.var == "NAV_X" || p.var == "NAV_Y") nav.push_back(LogEntry{p.time, p.var, p.val});
  const std::vector<Point> t = track(nav);
  BOOST_REQUIRE(!t.empty());
  BOOST_CHECK_MESSAGE(dist(t.back(), Point{0, 0}) <= 8.0,  // waypt_return's nm_radius
                      "home at " << t.back().x << "," << t.back().y);
}

}  // namespace

// Hung: test_failure sleeps 3 s of wall clock (30 mission seconds at warp 10, the guide's
// Figure 74 shows 29) when it completes. On waking the primary reads the standby's DRIVE+, posts
// its all-stop (IVPHELM_ALLSTOP = DisabledByStandbyHelm, zero DESIRED_*) and DISABLED, and falls
// silent, as in the reference run (whose original hang lasted 12.3 s of wall clock, 130 s there).
BOOST_AUTO_TEST_CASE(kilo_hang) {
  const auto log = runKilo(false);
  checkTakeover(log, "s11_kilo_hang", 2.27);
  const Takeover ours = takeover(log);
  BOOST_REQUIRE_GT(ours.disabled, 0);
  const double hung = ours.disabled - ours.last_beat;
  const double warped = 3 * std::stod(kKiloWarp);
  BOOST_CHECK_MESSAGE(hung > warped - 2 && hung < warped + 8,
                      "hung for " << hung << " mission seconds");
  BOOST_CHECK(!ours.primary_after_disabled);
  bool conceded = false, died = false;
  for (const Post& p : log) {
    if (p.app != "pHelmIvP") continue;
    if (p.var == "IVPHELM_ALLSTOP" && p.val == "DisabledByStandbyHelm") conceded = true;
    if (p.var == "IVPHELM_LIFE_EVENT" && p.val.find("bname=test_failure") != std::string::npos &&
        p.val.find("event=death") != std::string::npos)
      died = p.time >= ours.disabled - 1;
  }
  BOOST_CHECK(conceded);
  BOOST_CHECK(died);  // its completion, reported once the helm woke
}

// Crashed: test_failure aborts the primary; it is never heard from again, uProcessWatch
// notices, and the standby takes over just the same.
BOOST_AUTO_TEST_CASE(kilo_crash) {
  const auto log = runKilo(true);
  checkTakeover(log, "s11_kilo_crash", 2.04);
  const Takeover ours = takeover(log);
  BOOST_CHECK_LT(ours.disabled, 0);
  bool watched = false;
  for (const Post& p : log)
    if (p.var == "PROC_WATCH_EVENT" && p.val.find("[pHelmIvP]") != std::string::npos &&
        p.time > ours.last_beat)
      watched = true;
  BOOST_CHECK(watched);
}
