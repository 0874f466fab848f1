#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "MissionEvents.h"
#include "RunComparison.h"
#include "RunLog.h"

namespace {

// A small mission log: DEPLOY at `deploy`, a vehicle driving east at `speed` m/s from
// (0, y_offset) from then on, WPT_INDEX 1 at x = 50, RETURN=true at x = 100, home at
// x = 100 + `home_extra`. Written in the .alog form pLogger uses.
struct MissionLogSpec {
  double deploy = 10;
  double speed = 2;
  double y_offset = 0;
  bool return_before_index = false;
  bool with_index = true;
  std::string extra_var;  // posted once, if set
};

std::string writeLog(const std::string& dir, const std::string& name, const MissionLogSpec& s) {
  const std::string path = dir + "/" + name + ".alog";
  std::ofstream out(path);
  out << "%% LOG FILE:       " << path << "\n%% LOGSTART           1000.0\n";
  auto line = [&](double t, const std::string& var, const std::string& val) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%-15.5f", t);
    out << buf << " " << var << "  pTest  " << val << "\n";
  };
  line(1, "DEPLOY", "false");
  line(1, "RETURN", "false");
  line(s.deploy, "DEPLOY", "true");
  line(s.deploy, "RETURN", "false");  // a repeat: no event
  bool indexed = false, returned = false;
  for (int k = 0; k <= 80; ++k) {
    const double t = s.deploy + k;
    const double x = s.speed * k;
    std::ostringstream xs, ys;
    xs << x;
    ys << s.y_offset;
    line(t, "NAV_X", xs.str());
    line(t, "NAV_Y", ys.str());
    if (s.return_before_index && x >= 50 && !returned) {
      line(t, "RETURN", "true");
      returned = true;
    }
    if (s.with_index && x >= 50 && !indexed) {
      line(t, "WPT_INDEX", "1");
      indexed = true;
    }
    if (x >= 100 && !returned) {
      line(t, "RETURN", "true");
      returned = true;
    }
    if (x >= 120) {
      line(t, "MISSION", "complete");
      break;
    }
  }
  if (!s.extra_var.empty()) line(s.deploy + 1, s.extra_var, "1");
  return path;
}

struct Scratch {
  std::string dir;
  Scratch() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "alogcompare.XXXXXX").string();
    BOOST_REQUIRE(mkdtemp(tmpl.data()));
    dir = tmpl;
  }
  ~Scratch() { std::filesystem::remove_all(dir); }
};

RunLog load(const std::string& path, const CompareOptions& o) {
  RunLog log;
  std::string error;
  BOOST_REQUIRE_MESSAGE(log.read(path, o.wanted(), error), error);
  return log;
}

CompareOptions missionOptions() {
  CompareOptions o;
  o.event_vars = {"DEPLOY", "RETURN", "WPT_INDEX", "MISSION"};
  o.end = EventSpec{"MISSION", "complete"};
  o.presence = {"WPT_*", "EXTRA"};
  return o;
}

bool mentions(const CompareReport& r, const std::string& part) {
  for (const auto& p : r.problems)
    if (p.find(part) != std::string::npos) return true;
  return false;
}

}  // namespace

BOOST_AUTO_TEST_CASE(events_are_changes_after_the_alignment) {
  Scratch s;
  CompareOptions o = missionOptions();
  const RunLog log = load(writeLog(s.dir, "a", {}), o);
  NamePatternList vars;
  for (const auto& v : o.event_vars) vars.add(v);
  const auto events = missionEvents(log, vars, EventWindow{10, 1e9});
  // DEPLOY=true at 0; the repeated RETURN=false is no change; then the index, the return
  // and the end, each timed from the alignment.
  BOOST_REQUIRE_EQUAL(events.size(), 4u);
  BOOST_CHECK_EQUAL(events[0].var + "=" + events[0].value, "DEPLOY=true");
  BOOST_CHECK_EQUAL(events[0].time, 0);
  BOOST_CHECK_EQUAL(events[1].var, "WPT_INDEX");
  BOOST_CHECK_EQUAL(events[1].time, 25);
  BOOST_CHECK_EQUAL(events[2].var + "=" + events[2].value, "RETURN=true");
  BOOST_CHECK_EQUAL(events[2].time, 50);
  BOOST_CHECK_EQUAL(events[3].time, 60);
}

BOOST_AUTO_TEST_CASE(a_later_start_lines_up_on_the_alignment_event) {
  Scratch s;
  const CompareOptions o = missionOptions();
  MissionLogSpec later;
  later.deploy = 37.5;
  const CompareReport r =
      compareRuns(load(writeLog(s.dir, "a", {}), o), load(writeLog(s.dir, "b", later), o), o);
  BOOST_CHECK_MESSAGE(r.ok(), r.problems.front());
  BOOST_CHECK_EQUAL(r.events.size(), 4u);
  BOOST_CHECK_EQUAL(r.worst_time_diff, 0);
  BOOST_CHECK_SMALL(r.track_ab.max, 1e-9);
  BOOST_CHECK_CLOSE(r.window_b.align, 37.5, 1e-9);
}

BOOST_AUTO_TEST_CASE(slower_run_differs_in_time_beyond_the_tolerance) {
  Scratch s;
  CompareOptions o = missionOptions();
  MissionLogSpec slow;
  slow.speed = 1.8;  // 10% slower: the return comes 5.6 s late, past 2 s + 3% of 50 s
  const CompareReport r =
      compareRuns(load(writeLog(s.dir, "a", {}), o), load(writeLog(s.dir, "b", slow), o), o);
  BOOST_CHECK(mentions(r, "time: RETURN=true at 50.0 s in A, 56.0 s in B (+6.0 s"));
  BOOST_CHECK(r.track_ab.max < 1e-9);  // the same path, only slower
  // A looser tolerance accepts it.
  o.time_pct = 15;
  BOOST_CHECK(compareRuns(load(s.dir + "/a.alog", o), load(s.dir + "/b.alog", o), o).ok());
}

BOOST_AUTO_TEST_CASE(missing_events_swapped_order_offset_path_and_variables) {
  Scratch s;
  const CompareOptions o = missionOptions();
  MissionLogSpec other;
  other.return_before_index = true;  // RETURN and WPT_INDEX at the same moment: no swap
  other.y_offset = 7;                // 7 m north of A's path
  other.extra_var = "EXTRA";
  const CompareReport r =
      compareRuns(load(writeLog(s.dir, "a", {}), o), load(writeLog(s.dir, "b", other), o), o);
  BOOST_CHECK(mentions(r,
                       "order: WPT_INDEX=1 comes before RETURN=true in A (25.0 s, 50.0 s), "
                       "after it in B (25.0 s, 25.0 s)") == false);  // within the slack
  BOOST_CHECK(mentions(r, "time: RETURN=true at 50.0 s in A, 25.0 s in B"));
  BOOST_CHECK(mentions(r, "track: A at (0.0,0.0) 0.0 s is 7.0 m from B's path (tolerance 5 m)"));
  BOOST_CHECK(mentions(r, "variable only in B: EXTRA"));

  MissionLogSpec no_index;
  no_index.with_index = false;
  const CompareReport m =
      compareRuns(load(s.dir + "/a.alog", o), load(writeLog(s.dir, "c", no_index), o), o);
  BOOST_CHECK(mentions(m, "only in A: WPT_INDEX=1 at 25.0 s"));
  BOOST_CHECK(mentions(m, "variable only in A: WPT_INDEX"));
}

BOOST_AUTO_TEST_CASE(events_out_of_order_are_reported) {
  Scratch s;
  CompareOptions o = missionOptions();
  o.time_pct = 100;  // only the order matters here
  o.time_abs = 100;
  const std::string a = writeLog(s.dir, "a", {});
  // B: the index only comes at the very end, after the return.
  std::ofstream(s.dir + "/b.alog") << "%% LOGSTART 1\n"
                                   << "1 DEPLOY p true\n2 RETURN p true\n9 WPT_INDEX p 1\n"
                                   << "10 MISSION p complete\n2 NAV_X p 0\n2 NAV_Y p 0\n";
  o.track = false;
  const CompareReport r = compareRuns(load(a, o), load(s.dir + "/b.alog", o), o);
  BOOST_CHECK(mentions(r,
                       "order: WPT_INDEX=1 comes before RETURN=true in A (25.0 s, 50.0 s), "
                       "after it in B (8.0 s, 1.0 s)"));
}

BOOST_AUTO_TEST_CASE(no_alignment_event) {
  Scratch s;
  CompareOptions o = missionOptions();
  o.align = EventSpec{"START", "now"};
  const RunLog a = load(writeLog(s.dir, "a", {}), o);
  const CompareReport r = compareRuns(a, a, o);
  BOOST_REQUIRE_EQUAL(r.problems.size(), 2u);
  BOOST_CHECK(mentions(r, "never posts START=now, the alignment event"));
  BOOST_CHECK(!r.aligned);
}

BOOST_AUTO_TEST_CASE(repeated_log_lines_are_read_once) {
  Scratch s;
  std::ofstream(s.dir + "/r.alog") << "%% LOGSTART 1\n1 DEPLOY p true\n3 X p 1\n"
                                   << "1 DEPLOY p true\n2 X p 2\n";
  CompareOptions o;
  o.event_vars = {"X"};
  const RunLog log = load(s.dir + "/r.alog", o);
  BOOST_REQUIRE_EQUAL(log.posts().size(), 3u);  // sorted, the repeat dropped
  BOOST_CHECK_EQUAL(log.posts()[1].var, "X");
  BOOST_CHECK_EQUAL(log.posts()[1].value, "2");
  BOOST_CHECK(log.variables().count("DEPLOY"));
}
