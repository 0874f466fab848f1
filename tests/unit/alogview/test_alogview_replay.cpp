// alogview's replay from a log written here: the scene at a given time (through the one scene
// model), a rebuild that agrees with feeding everything, stepping, two logs on one clock, a
// gzip copy, the helm's state, the IvP functions and the variable histories.
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <cstdlib>

#include "AlogView.h"
#include "HelmTimeline.h"
#include "IpfTimeline.h"
#include "PngCodec.h"
#include "ReplayLogs.h"
#include "SceneReplay.h"
#include "SyntheticLog.h"
#include "VariableHistory.h"

namespace {

// alpha drives east along y = -20 at 1 m/s for 200 s, reporting every second; a waypoint
// marker comes at 10 s and is erased at 120 s; the helm posts summaries and functions.
void writeMission(SyntheticLog& log) {
  log.post(0.5, "DB_TIME", "MOOSDB_alpha", "1000000000.5");
  for (int t = 1; t <= 200; ++t) {
    log.report(t, "alpha", t, -20);
    if (t == 10) log.post(t, "VIEW_POINT", "pHelmIvP:waypt", "x=50,y=-20,label=wpt,vertex_size=4");
    if (t == 120) log.post(t, "VIEW_POINT", "pHelmIvP:waypt", "x=50,y=-20,label=wpt,active=false");
    if (t % 3 == 0) log.post(t, "VIEW_POINT", "pHelmIvP:waypt", "x=" + std::to_string(t) + ",y=5");
    log.post(t + 0.1, "NAV_X", "uSimMarine", std::to_string(t));
    if (t == 5)
      log.post(t, "IVPHELM_SUMMARY", "pHelmIvP",
               "iter=1,utc_time=1000000005.00,ofnum=1,warnings=0,solve_time=0.00,create_time=0.00,"
               "loop_time=0.00,var=speed:1.2,var=course:90,halted=false,modes=MODE@ACTIVE,"
               "running_bhvs=none,active_bhvs=waypt$1000000005.00$100.00000$1$0.00000$0/0$1$$,"
               "idle_bhvs=loiter$1000000005.00$n/a,completed_bhvs=none,"
               "ivpdomain=\"course,0,359,360:speed,0,4,41\"");
    if (t > 5) {
      std::string s =
          "iter=" + std::to_string(t - 4) + ",utc_time=" + std::to_string(1000000000 + t);
      if (t == 150)
        s += ",modes=MODE@RETURNING,active_bhvs=loiter$1000000150.00$50.00000$1$0.0$n/"
             "a$1$$,idle_bhvs=waypt$1000000150.00$0/0";
      log.post(t, "IVPHELM_SUMMARY", "pHelmIvP", s);
      // One piece over the whole domain: value 2.5 * speed index + 10 (course ignored).
      const std::string bhv = t >= 150 ? "loiter" : "waypt";
      const std::string ctx = std::to_string(t - 4) + ":" + bhv;
      log.post(t, "BHV_IPF", "pHelmIvP:" + bhv,
               "P," + bhv + "^" + std::to_string(t - 4) + ",1,1,H," + std::to_string(ctx.size()) +
                   "," + ctx +
                   ",2,1,1,100,D,course;0;359;360:speed;0;4;41,G,359,40,F,0,359,0,40,0,2.5,10");
    }
    if (t == 60) log.post(t, "BHV_WARNING", "pHelmIvP:waypt", "something odd");
    if (t == 70) log.post(t, "TRAIL_RESET", "uPokeDB", "alpha");
  }
  log.close();
}

struct Fixture {
  SyntheticLog log;
  ReplayLogs logs;
  Fixture() {
    writeMission(log);
    std::string why;
    BOOST_REQUIRE_MESSAGE(logs.open({log.path}, why), why);
    while (logs.indexSome()) {
    }
  }
};

}  // namespace

BOOST_AUTO_TEST_CASE(the_index_knows_the_log_without_keeping_its_lines) {
  Fixture f;
  const AlogFileIndex& log = f.logs.log(0);
  BOOST_TEST(log.complete());
  BOOST_TEST(f.logs.name(0) == "alpha");  // from MOOSDB_alpha
  BOOST_REQUIRE(log.logStart());
  BOOST_TEST(*log.logStart() == 1000000000.0);
  BOOST_TEST(log.variables().at("NODE_REPORT_LOCAL").count == 200u);
  BOOST_TEST(log.variables().at("NAV_X").numeric);
  BOOST_TEST(!log.variables().at("NODE_REPORT_LOCAL").numeric);
  BOOST_TEST(log.entries("NODE_REPORT_LOCAL").size() == 200u);
  BOOST_TEST(log.entries("NAV_X").empty());  // not tracked: scanned when asked for
  BOOST_TEST(log.scan("NAV_X").size() == 200u);
  BOOST_TEST(log.keys("NODE_REPORT_LOCAL").at("v:alpha").size() == 200u);
  BOOST_TEST(f.logs.startTime() == 0.5);
  BOOST_TEST(f.logs.endTime() == 200.1, boost::test_tools::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(the_scene_at_a_time_has_the_vehicle_where_its_last_report_put_it) {
  Fixture f;
  SceneReplay replay(f.logs, {});
  replay.seek(42.5);
  const Scene::Vehicle* v = replay.scene().vehicle("alpha");
  BOOST_REQUIRE(v);
  BOOST_TEST(v->x == 42);
  BOOST_TEST(v->y == -20);
  BOOST_TEST(v->trail.size() == 42u);
  BOOST_TEST(replay.scene().shapes().find(ShapeKind::Point, "wpt"));
  replay.seek(130);  // after the erase, and after the trail reset at 70
  BOOST_TEST(!replay.scene().shapes().find(ShapeKind::Point, "wpt"));
  BOOST_TEST(replay.scene().vehicle("alpha")->trail.size() == 60u);
  replay.seek(5);  // back: rebuilt
  BOOST_TEST(replay.scene().vehicle("alpha")->x == 5);
  BOOST_TEST(!replay.scene().shapes().find(ShapeKind::Point, "wpt"));
}

BOOST_AUTO_TEST_CASE(a_rebuild_shows_what_feeding_every_line_shows) {
  Fixture f;
  SceneReplay replay(f.logs, {});
  for (double t : {3.0, 33.3, 69.9, 70.0, 119.0, 121.0, 199.0, 500.0}) {
    replay.rebuild(t);
    auto full = replay.fullReplay(t);
    const Scene& a = replay.scene();
    BOOST_TEST(a.vehicles().size() == full->vehicles().size());
    for (const auto& [name, v] : full->vehicles()) {
      const Scene::Vehicle* w = a.vehicle(name);
      BOOST_REQUIRE(w);
      BOOST_TEST(w->x == v.x);
      BOOST_TEST((w->trail == v.trail), "trail at " << t);
    }
    std::vector<std::string> ka, kb;
    for (const auto& [id, e] : a.shapes().entries()) ka.push_back(shapeKey(e.shape));
    for (const auto& [id, e] : full->shapes().entries()) kb.push_back(shapeKey(e.shape));
    BOOST_TEST(ka.size() == kb.size(), "shapes at " << t);
  }
  // Stepping forward second by second ends where a rebuild does.
  SceneReplay stepped(f.logs, {});
  for (double t = 0; t <= 150; t += 1) stepped.seek(t);
  BOOST_TEST(stepped.generation() == 1u);  // built once, then fed
  replay.rebuild(150);
  BOOST_TEST(stepped.scene().vehicle("alpha")->trail == replay.scene().vehicle("alpha")->trail);
  BOOST_TEST(stepped.scene().shapes().size() == replay.scene().shapes().size());
}

BOOST_AUTO_TEST_CASE(a_rebuild_feeds_only_the_lines_that_decide_the_scene) {
  Fixture f;
  SceneReplay::Setup setup;
  setup.settings.trails_length = 10;
  SceneReplay replay(f.logs, setup);
  replay.rebuild(199);
  // 11 reports, the unlabeled points (at most all 66), no erased marker, no resets before.
  BOOST_TEST(replay.linesFed() < 100u);
  BOOST_TEST(replay.scene().vehicle("alpha")->trail.size() == 10u);
}

BOOST_AUTO_TEST_CASE(two_logs_play_on_one_clock_from_their_logstarts) {
  Fixture f;
  SyntheticLog other("bravo.alog", 1000000030.0);  // started 30 s later
  other.post(0.2, "DB_TIME", "MOOSDB_bravo", "0");
  for (int t = 1; t <= 50; ++t) other.report(t, "bravo", 0, t);
  other.close();
  ReplayLogs logs;
  std::string why;
  BOOST_REQUIRE(logs.open({f.log.path, other.path}, why));
  logs.indexUntil(1e9);
  BOOST_TEST(logs.shift(1) == 30);
  SceneReplay replay(logs, {});
  replay.seek(40);
  BOOST_TEST(replay.scene().vehicle("alpha")->x == 40);
  BOOST_REQUIRE(replay.scene().vehicle("bravo"));
  BOOST_TEST(replay.scene().vehicle("bravo")->y == 10);  // its own 10 s
  BOOST_TEST(logs.endTime() == 200.1, boost::test_tools::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(a_gzip_log_replays_as_the_plain_one) {
  Fixture f;
  const std::string gz = f.log.path + ".gz";
  BOOST_REQUIRE(std::system(("gzip -c " + f.log.path + " > " + gz).c_str()) == 0);
  ReplayLogs logs;
  std::string why;
  BOOST_REQUIRE_MESSAGE(logs.open({gz}, why), why);
  while (logs.indexSome()) {
  }
  BOOST_TEST(logs.log(0).variables().at("NODE_REPORT_LOCAL").count == 200u);
  SceneReplay replay(logs, {});
  replay.seek(77);
  BOOST_TEST(replay.scene().vehicle("alpha")->x == 77);
  BOOST_TEST(logs.log(0).scan("NAV_X").size() == 200u);
}

BOOST_AUTO_TEST_CASE(the_helm_state_is_the_summary_journal_applied_up_to_then) {
  Fixture f;
  HelmTimeline helm(f.logs.log(0));
  BOOST_TEST(helm.hasHelm());
  HelmTimeline::State s = helm.stateAt(100);
  BOOST_TEST(s.summary.iteration() == 96);
  BOOST_REQUIRE(s.summary.behaviors("active").size() == 1u);
  BOOST_TEST(s.summary.behaviors("active")[0].name == "waypt");
  BOOST_TEST(s.summary.modes() == std::vector<std::string>{"MODE@ACTIVE"});
  s = helm.stateAt(160);
  BOOST_TEST(s.summary.behaviors("active")[0].name == "loiter");
  BOOST_TEST(s.summary.behaviors("idle")[0].name == "waypt");
  BOOST_TEST(helm.stateAt(4).summary.empty());
  // Going back gives the earlier state again (snapshots, not a running total).
  BOOST_TEST(helm.stateAt(100).summary.behaviors("active")[0].name == "waypt");
  const auto modes = helm.modeHistory(200, 10);
  BOOST_REQUIRE(modes.size() == 2u);
  BOOST_TEST(modes[0].text == "MODE@RETURNING");
  size_t upto = 0, total = 0;
  BOOST_TEST(helm.recent("BHV_WARNING", 50, 5, &upto, &total).empty());
  BOOST_TEST(total == 1u);
  BOOST_TEST(helm.recent("BHV_WARNING", 61, 5, &upto, &total).size() == 1u);
}

BOOST_AUTO_TEST_CASE(the_ivp_functions_are_the_latest_iterations_sampled) {
  Fixture f;
  IpfTimeline ipf(f.logs.log(0), 10, 41);
  IpfFrame frame = ipf.frameAt(100.5);
  BOOST_TEST(frame.iteration == 96);
  BOOST_REQUIRE(frame.functions.size() == 1u);
  const IpfSample& s = frame.functions[0];
  BOOST_TEST(s.behavior == "waypt");
  BOOST_TEST(s.pieces == 1);
  BOOST_TEST(s.pwt == 100);
  BOOST_TEST(s.x_var == "course");
  BOOST_TEST(s.y_var == "speed");
  BOOST_TEST(s.xs.size() == 36u);  // every 10 degrees
  BOOST_TEST(s.ys.size() == 41u);
  // At speed 2 (index 20): 2.5 * 20 + 10.
  BOOST_TEST(s.values[20 * s.xs.size() + 3] == 60, boost::test_tools::tolerance(1e-6));
  BOOST_TEST(s.max == 110, boost::test_tools::tolerance(1e-6));
  BOOST_REQUIRE(frame.collective);
  BOOST_TEST(frame.collective->values[20 * s.xs.size()] == 6000,
             boost::test_tools::tolerance(1e-6));
  BOOST_TEST(ipf.frameAt(160).functions[0].behavior == "loiter");
  BOOST_TEST(ipf.frameAt(2).iteration == -1);
}

BOOST_AUTO_TEST_CASE(a_variable_history_has_the_past_and_the_pending_posts) {
  Fixture f;
  const AlogFileIndex& log = f.logs.log(0);
  std::vector<HistoryRow> past, future;
  historyRows(log, log.scan("NAV_X"), "alpha", 0, 50.5, 3, 2, past, future);
  BOOST_REQUIRE(past.size() == 3u);
  BOOST_REQUIRE(future.size() == 2u);
  BOOST_TEST(past.back().value == "50");
  BOOST_TEST(past.back().source == "uSimMarine");
  BOOST_TEST(future.front().value == "51");
  past.clear();
  historyRows(log, log.entries("BHV_IPF"), "alpha", 0, 10, 1, 0, past, future);
  BOOST_TEST(past.back().aux == "waypt");
  const PlotSeries s = plotSeries(log, log.scan("NAV_X"), 0, 0, 201, 20);
  BOOST_TEST(s.min == 1);
  BOOST_TEST(s.max == 200);
  BOOST_TEST(s.t.size() == 20u);
}

BOOST_AUTO_TEST_CASE(the_command_line_takes_the_originals_options_and_ours) {
  AlogViewOptions o;
  std::string why;
  BOOST_REQUIRE(parseAlogViewOptions(
      {"a.alog", "--bg=MIT_SP.tif", "--lp=henry:NAV_X", "--geometry=small", "--hash_viewable=true",
       "-q", "--png=out.png", "--time=12.5", "b.alog.gz"},
      "// a comment\ntrails_color=red\n--zoom=2\n", o, why));
  BOOST_TEST(o.files == std::vector<std::string>({"a.alog", "b.alog.gz"}));
  BOOST_TEST(o.backgrounds == std::vector<std::string>{"MIT_SP.tif"});
  BOOST_TEST(o.width == 980);
  BOOST_TEST(o.height == 770);
  BOOST_TEST(o.quick);
  BOOST_TEST(o.zoom == 2);
  BOOST_TEST(*o.time == 12.5);
  SceneSettings s;
  std::vector<std::string> warnings;
  applySceneOptions(o, s, warnings);
  BOOST_TEST(s.hash_viewable);
  BOOST_TEST(s.trails_color == "red");
  BOOST_TEST(warnings.empty());
  AlogViewOptions bad;
  BOOST_TEST(!parseAlogViewOptions({"--geometry=huge", "a.alog"}, "", bad, why));
  BOOST_TEST(!parseAlogViewOptions({"--zoom=2"}, "", bad, why));  // no log
}

BOOST_AUTO_TEST_CASE(a_png_frame_has_the_vehicle_in_its_colour_where_it_was) {
  Fixture f;
  AlogViewOptions o;
  o.files = {f.log.path};
  AlogView view(o);
  std::string why;
  std::ostringstream notes;
  BOOST_REQUIRE(view.open(why, notes));
  // A view of known scale: 0.25 m a pixel centred on (100, -20).
  const SceneView v{100, -20, 0.25};
  const Image img = view.frame(140, 400, 300, v);
  BOOST_REQUIRE(!img.empty());
  auto pixel = [&](double x, double y) {
    const int px = static_cast<int>(std::lround((x - v.cx) / v.mpp + 200));
    const int py = static_cast<int>(std::lround(150 - (y - v.cy) / v.mpp));
    return img.at(px, py);
  };
  const uint8_t* at = pixel(140, -20);  // the active vehicle: red
  BOOST_TEST((at[0] > 200 && at[1] < 60 && at[2] < 60),
             int(at[0]) << "," << int(at[1]) << "," << int(at[2]));
  const uint8_t* away = pixel(120, 10);  // open water: the background gray
  BOOST_TEST((away[0] == away[1] && away[1] == away[2] && away[0] > 100 && away[0] < 160));
  // A PNG written by renderPng decodes to the same size.
  const std::string out = (f.log.dir / "frame.png").string();
  BOOST_REQUIRE_MESSAGE(view.renderPng(out, 60, why), why);
  std::ifstream in(out, std::ios::binary);
  const auto png = decodePng(std::string(std::istreambuf_iterator<char>(in), {}));
  BOOST_REQUIRE(png);
  BOOST_TEST(png->width == o.width);
}
