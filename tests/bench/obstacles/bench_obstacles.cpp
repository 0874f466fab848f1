// bench_obstacles: one key=value line per case.
//   obstacle_mgr_engine  the ObstacleManager engine fed 2,000 points a second spread over 50
//                        obstacles, iterated at 4 Hz as pObstacleMgr's AppTick: CPU per
//                        iteration, per point, and the share of one core per simulated second;
//   obstacle_mgr_app     pObstacleMgr itself with a real MOOSDB, a wire client publishing the
//                        same stream in 10 ms packets: points sent and counted (its appcast),
//                        its CPU share (/proc);
//   helm_avoid20         a helm with the Bo-Alpha AvoidObstacle template and a waypoint, 20
//                        obstacles alerted around ownship so 20 behaviors are spawned and
//                        active: CPU per iteration (mean and worst), pieces per function.
// --quick runs each briefly (the CTest smoke run).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <iostream>
#include <random>
#include <string>
#include <thread>

#include "BehaviorFileReader.h"
#include "BehaviorLibraryLoader.h"
#include "HelmEngine.h"
#include "MBUtils.h"
#include "MOOSDBProcess.h"
#include "ObstacleGeometry.h"
#include "ObstacleManager.h"
#include "TestProcess.h"
#include "WireTestClient.h"

namespace {

double cpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

// 50 obstacle centres on a 10 x 5 grid 30 m apart.
std::pair<double, double> centre(int k) { return {30.0 * (k % 10), -30.0 * (k / 10)}; }

void managerEngine(double sim_seconds) {
  ObstacleManagerSettings s;
  s.max_pts_per_cluster = 20;
  ObstacleManager m(s);
  m.handleAlertRequest("name=avd_ob_,update_var=OBSTACLE_ALERT,alert_range=40");
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> jitter(-3, 3);
  std::uniform_int_distribution<int> pick(0, 49);
  const int per_iteration = 500;  // 2,000 points/s at 4 Hz
  double handle = 0, iterate = 0;
  int iterations = 0;
  size_t posts = 0;
  for (double t = 0; t < sim_seconds; t += 0.25, ++iterations) {
    m.setOwnship(std::fmod(t * 2, 270), -60);
    const double a = cpuSeconds();
    for (int i = 0; i < per_iteration; ++i) {
      const auto [cx, cy] = centre(pick(rng));
      m.handleTrackedFeature("x=" + doubleToString(cx + jitter(rng), 2) +
                                 ",y=" + doubleToString(cy + jitter(rng), 2) + ",label=ob_" +
                                 std::to_string(static_cast<int>(cx / 30 + 10 * (-cy / 30))),
                             t);
    }
    const double b = cpuSeconds();
    posts += m.iterate(t).size();
    iterate += cpuSeconds() - b;
    handle += b - a;
  }
  const double points = static_cast<double>(iterations) * per_iteration;
  std::cout << "name=obstacle_mgr_engine obstacles=" << m.obstacles().size()
            << " points_per_s=2000 sim_s=" << doubleToStringX(sim_seconds)
            << " iterate_us=" << doubleToString(iterate / iterations * 1e6, 1)
            << " point_us=" << doubleToString(handle / points * 1e6, 2)
            << " core_share=" << doubleToString((handle + iterate) / sim_seconds, 4)
            << " posts=" << posts << "\n";
}

void managerApp(double seconds) {
  using moos::test::MOOSDBProcess;
  using moos::test::TestProcess;
  using moos::test::WireTestClient;
  MOOSDBProcess db({}, "Community = bench\n");
  const std::string mission = moos::test::writeTempFile(
      "ServerHost = 127.0.0.1\nServerPort = " + std::to_string(db.port()) +
          "\nCommunity = bench\nTERM_REPORTING = false\n\n"
          "ProcessConfig = pObstacleMgr\n{\n  AppTick = 4\n  CommsTick = 4\n}\n",
      ".moos");
  WireTestClient pub(db.port());
  pub.handshake("uSensor");
  pub.registerVar("OBM_CONNECT");
  TestProcess mgr("pObstacleMgr", {mission});
  pub.collect([](const CMOOSMsg& m) { return m.GetKey() == "OBM_CONNECT"; }, 15);
  pub.notify("OBM_ALERT_REQUEST",
             std::string("name=avd_ob_,update_var=OBSTACLE_ALERT,alert_range=40"));
  pub.notify("NAV_X", 135.0);
  pub.notify("NAV_Y", -60.0);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> jitter(-3, 3);
  std::uniform_int_distribution<int> pick(0, 49);
  const double cpu0 = moos::test::cpuSeconds(mgr.pid());
  const auto start = std::chrono::steady_clock::now();
  long sent = 0;
  for (int packet = 0; packet < seconds * 100; ++packet) {
    // 20 points every 10 ms: 2,000 a second.
    for (int i = 0; i < 20; ++i, ++sent) {
      const int k = pick(rng);
      const auto [cx, cy] = centre(k);
      pub.notify("TRACKED_FEATURE", "x=" + doubleToString(cx + jitter(rng), 2) +
                                        ",y=" + doubleToString(cy + jitter(rng), 2) + ",label=ob_" +
                                        std::to_string(k));
    }
    std::this_thread::sleep_until(start + std::chrono::milliseconds(10 * (packet + 1)));
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double cpu = moos::test::cpuSeconds(mgr.pid()) - cpu0;
  // Its appcasts (one per iteration while asked for) count what it took in: read them until
  // the count reaches what was sent, or stops growing for good. (A reader made now: the DB
  // drops a client that stays silent for 5 s, as one would while the points go out.)
  WireTestClient watch(db.port());
  watch.handshake("uWatch");
  watch.registerVar("APPCAST");
  long received = -1;
  unsigned int clusters = 0;
  watch.notify("APPCAST_REQ",
               std::string("node=bench,app=pObstacleMgr,duration=10,key=bench,thresh=any"));
  watch.collect(
      [&](const CMOOSMsg& m) {
        if (m.GetKey() != "APPCAST") return false;
        const std::string& text = m.GetString();
        const auto at = text.find("Points Received:");
        if (at != std::string::npos) received = std::atol(text.c_str() + at + 16);
        const auto cl = text.find("Clusters:");
        if (cl != std::string::npos)
          clusters = static_cast<unsigned int>(std::atol(text.c_str() + cl + 9));
        return received >= sent;
      },
      10);
  std::cout << "name=obstacle_mgr_app points_sent=" << sent << " points_received=" << received
            << " clusters=" << clusters << " wall_s=" << doubleToString(wall, 2)
            << " cpu_pct=" << doubleToString(100 * cpu / wall, 1) << "\n";
}

void helmAvoid20(double cpu_budget, int ttc) {
  BehaviorRegistry registry;
  LibraryLoadReport report;
  for (const auto& dir : behaviorSearchPath({})) loadBehaviorDirectory(dir, registry, report);
  HelmOptions options;
  options.domain.addDomain("course", 0, 359, 360);
  options.domain.addDomain("speed", 0, 4, 21);
  options.start_in_drive = true;
  HelmEngine helm(options, registry);
  BehaviorFile file;
  BehaviorFileReader(file).readText(
      "Behavior = BHV_AvoidObstacleV24\n{\n name = avd_ob_\n pwt = 500\n templating = spawn\n"
      " updates = OBSTACLE_ALERT\n allowable_ttc = " +
          std::to_string(ttc) +
          "\n min_util_cpa_dist = 3\n max_util_cpa_dist = 7\n pwt_outer_dist = 60\n"
          " pwt_inner_dist = 5\n completed_dist = 80\n}\n"
          "Behavior = BHV_Waypoint\n{\n name = wpt\n pwt = 100\n speed = 1.4\n"
          " points = 200,0\n lead = 8\n}\n",
      "bench.bhv");
  helm.configure(file);
  if (!helm.getConfigProblems().empty()) {
    std::cout << "name=helm_avoid20 error=" << helm.getConfigProblems()[0] << "\n";
    return;
  }
  // 20 octagons of radius 3, 12 to 40 m around ownship, none closer than 6 m to another.
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> ang(0, 2 * M_PI), rad(12, 40);
  std::vector<XYPolygon> obs;
  while (obs.size() < 20) {
    const double a = ang(rng), r = rad(rng);
    XYPolygon o = octagon(r * std::cos(a), r * std::sin(a), 3, 0);
    bool clear = true;
    for (const XYPolygon& p : obs) clear = clear && polygonDistance(o, p) >= 6;
    if (clear) obs.push_back(o);
  }
  double t = 0.25;
  helm.setCurrTime(t);
  helm.handleMail("NAV_X", 0.0);
  helm.handleMail("NAV_Y", 0.0);
  helm.handleMail("NAV_SPEED", 1.4);
  helm.iterate(t);
  for (size_t i = 0; i < obs.size(); ++i) {
    const std::string id = "ob_" + std::to_string(i);
    helm.handleMail("OBSTACLE_ALERT", "name=avd_ob_" + id + "#poly=" + obs[i].get_spec_pts(2) +
                                          ",label=" + id + "#id=" + id);
  }
  int iterations = 0;
  size_t active = 0, pieces = 0, functions = 0;
  double worst = 0, create = 0;
  const double start = cpuSeconds();
  while (cpuSeconds() - start < cpu_budget || iterations < 20) {
    t += 0.25;
    helm.setCurrTime(t);
    // Ownship circles slowly among them (radius 2 m), so every function is rebuilt.
    helm.handleMail("NAV_X", 2 * std::cos(t / 10));
    helm.handleMail("NAV_Y", 2 * std::sin(t / 10));
    helm.handleMail("NAV_HEADING", std::fmod(t * 5.7, 360));
    const double a = cpuSeconds();
    const auto r = helm.iterate(t);
    worst = std::max(worst, cpuSeconds() - a);
    ++iterations;
    active = 0;
    for (const auto& b : r.behaviors)
      if (b.produced && b.name.rfind("avd_ob_", 0) == 0) {
        ++active;
        pieces += static_cast<size_t>(b.pieces);
        create += b.create_time;
        ++functions;
      }
  }
  const double per_iter_us = (cpuSeconds() - start) / iterations * 1e6;
  std::cout << "name=helm_avoid20 allowable_ttc=" << ttc << " active_avoid=" << active
            << " iterations=" << iterations << " iterate_us=" << doubleToString(per_iter_us, 1)
            << " worst_us=" << doubleToString(worst * 1e6, 1)
            << " pieces_per_function=" << (functions ? pieces / functions : 0)
            << " build_us_per_function="
            << doubleToString(functions ? create / functions * 1e6 : 0, 1) << "\n";
}

}  // namespace

int main(int argc, char* argv[]) {
  const std::string arg = argc > 1 ? argv[1] : "";
  const bool quick = arg == "--quick";
  // --app=SECONDS: only the app case, that long.
  if (arg.rfind("--app=", 0) == 0) return managerApp(std::stod(arg.substr(6))), 0;
  managerEngine(quick ? 5 : 60);
  managerApp(quick ? 2 : 20);
  helmAvoid20(quick ? 0.2 : 2.0, 5);
  helmAvoid20(quick ? 0.2 : 2.0, 20);
  return 0;
}
