// bench_viewer: pMarineViewer under the issue's load: 50 vehicles reporting at 4 Hz and
// 2,000 VIEW_* shapes (1,000 polygons, 500 seglists, 500 points). It measures the viewer's
// CPU headless (nobody on the page), then with a page open in headless Chromium redrawing
// every animation frame (?bench=1): the viewer's CPU, the page's frame rate, the WebSocket
// bytes per second into the page, and the time of a 1280x800 OSMesa snapshot. Prints one
// key=value line per figure.
//
//   bench_viewer            full run (20 s a phase)
//   bench_viewer --quick    a few seconds a phase (the CTest smoke run)
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "HeadlessBrowser.h"
#include "MOOSDBProcess.h"
#include "ServedPort.h"
#include "TestProcess.h"
#include "WireTestClient.h"

using namespace moos::test;
using Clock = std::chrono::steady_clock;

namespace {

constexpr int kVehicles = 50;
constexpr double kReportHz = 4;

void result(const std::string& key, double value) {
  std::printf("%s=%.6g\n", key.c_str(), value);
  std::fflush(stdout);
}

std::string report(int i, double t) {
  // Each vehicle on its own circle of 40 m, a lap a minute.
  const double cx = (i % 10) * 120.0, cy = -(i / 10) * 120.0;
  const double a = t * 2 * M_PI / 60 + i;
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "NAME=v%02d,X=%.2f,Y=%.2f,SPD=4.2,HDG=%.1f,DEP=0,TYPE=kayak,"
                "MODE=MODE@ACTIVE:SURVEYING,ALLSTOP=clear,LENGTH=4,TIME=%.2f",
                i, cx + 40 * std::cos(a), cy + 40 * std::sin(a),
                std::fmod(360 + 90 - a * 180 / M_PI - 90, 360.0), t);
  return buf;
}

void postShapes(WireTestClient& c) {
  std::vector<CMOOSMsg> batch;
  auto flush = [&] {
    c.send(batch);
    batch.clear();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  };
  for (int i = 0; i < 1000; ++i) {
    const double x = (i % 40) * 30.0, y = -(i / 40) * 30.0;
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "pts={%.0f,%.0f:%.0f,%.0f:%.0f,%.0f:%.0f,%.0f},label=poly%d,edge_color=orange", x,
                  y, x + 20, y, x + 20, y - 20, x, y - 20, i);
    batch.push_back(c.makeNotify("VIEW_POLYGON", std::string(buf)));
    if (batch.size() == 100) flush();
  }
  for (int i = 0; i < 500; ++i) {
    const double x = (i % 25) * 48.0, y = -(i / 25) * 60.0;
    char buf[256];
    std::snprintf(buf, sizeof buf, "pts={%.0f,%.0f:%.0f,%.0f:%.0f,%.0f},label=seg%d", x, y, x + 30,
                  y - 10, x + 40, y - 40, i);
    batch.push_back(c.makeNotify("VIEW_SEGLIST", std::string(buf)));
    if (batch.size() == 100) flush();
  }
  for (int i = 0; i < 500; ++i) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "x=%d,y=%d,label=pt%d,vertex_size=3", (i % 25) * 48 + 5,
                  -(i / 25) * 60 - 5, i);
    batch.push_back(c.makeNotify("VIEW_POINT", std::string(buf)));
    if (batch.size() == 100) flush();
  }
  flush();
}

}  // namespace

int main(int argc, char* argv[]) {
  const bool quick = argc > 1 && std::string(argv[1]) == "--quick";
  const double phase_s = quick ? 4 : 20;
  try {
    MOOSDBProcess db;
    const std::string mission = writeTempFile(
        "ServerHost = 127.0.0.1\nServerPort = " + std::to_string(db.port()) +
            "\nCommunity = shoreside\nMOOSTimeWarp = 1\nTERM_REPORTING = false\n\n"
            "ProcessConfig = pMarineViewer\n{\n  AppTick = 4\n  CommsTick = 4\n  http_port = 0\n"
            "  trails_length = 100\n}\n",
        ".moos");
    TestProcess viewer("pMarineViewer", {mission});
    if (!viewer.waitForOutput("serving http://", 20))
      throw std::runtime_error("viewer did not start");
    const int port = servedPort(viewer.output()).value_or(0);
    const std::string base = "http://127.0.0.1:" + std::to_string(port);

    WireTestClient feed(db.port());
    feed.handshake("bench_feed");
    // The MOOSDB drops mail for a client that falls behind (its bounded queues), which a
    // loaded machine makes of the viewer during a burst of 2,000 shapes: the shapes are
    // posted again (the same labels) until the viewer holds them all.
    auto shapesHeld = [&] {
      const std::string state = httpGet(port, "/state.json");
      std::smatch n;
      return std::regex_search(state, n, std::regex(R"("shapes":(\d+))")) ? std::stoi(n[1]) : 0;
    };
    for (int round = 0; round < 10 && shapesHeld() < 2000; ++round) {
      postShapes(feed);
      for (int i = 0; i < 20 && shapesHeld() < 2000; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(250));
    }
    result("shapes_in_viewer", shapesHeld());

    // The feeder runs for the whole benchmark on its own thread: 50 reports every 250 ms.
    std::atomic<bool> stop{false};
    std::atomic<long> reports{0};
    std::thread feeder([&] {
      const auto start = Clock::now();
      auto next = start;
      while (!stop) {
        const double t = std::chrono::duration<double>(Clock::now() - start).count();
        std::vector<CMOOSMsg> batch;
        for (int i = 0; i < kVehicles; ++i)
          batch.push_back(feed.makeNotify("NODE_REPORT", report(i, t)));
        feed.send(batch);
        reports += kVehicles;
        next += std::chrono::milliseconds(static_cast<int>(1000 / kReportHz));
        std::this_thread::sleep_until(next);
      }
    });
    // Stops the feeder on every way out, exceptions included.
    struct Join {
      std::atomic<bool>& stop;
      std::thread& t;
      ~Join() {
        stop = true;
        if (t.joinable()) t.join();
      }
    } join{stop, feeder};
    auto phase = [&](const char* name, const std::function<void()>& during) {
      const double c0 = cpuSeconds(viewer.pid());
      const long r0 = reports;
      const auto t0 = Clock::now();
      during();
      const double dt = std::chrono::duration<double>(Clock::now() - t0).count();
      result(std::string("viewer_cpu_pct_") + name, 100 * (cpuSeconds(viewer.pid()) - c0) / dt);
      result(std::string("node_reports_per_s_") + name, (reports - r0) / dt);
    };
    std::this_thread::sleep_for(std::chrono::seconds(2));  // shapes in, vehicles known
    phase("headless", [&] { std::this_thread::sleep_for(std::chrono::duration<double>(phase_s)); });

    if (HeadlessBrowser::available()) {
      HeadlessBrowser browser(1280, 800);
      browser.navigate(base + "/?bench=1");
      // The whole scene for the figures; the smoke run, which may share a loaded machine
      // where the MOOSDB drops a starved viewer's mail, only needs the page working.
      const std::string whole = quick ? "Object.keys(pmv.vehicles()).length >= 1 && "
                                        "pmv.items().size >= 1000"
                                      : "Object.keys(pmv.vehicles()).length == 50 && "
                                        "pmv.items().size >= 2100";
      if (!browser.waitUntil("window.pmv && " + whole, 90))
        throw std::runtime_error(
            "the page never showed the whole scene: " +
            browser.evaluate("window.pmv && JSON.stringify(pmv.stats) + "
                             "' items ' + pmv.items().size + ' ' + "
                             "JSON.stringify(Array.from(pmv.items().keys())"
                             ".filter(k => !/^(polygon|seglist|point):/.test(k)))"));
      result("page_items", browser.evaluateNumber("pmv.items().size"));
      double f0 = 0, b0 = 0, fps = 0, bps = 0;
      phase("page_open", [&] {
        f0 = browser.evaluateNumber("pmv.stats.frames");
        b0 = browser.evaluateNumber("pmv.stats.bytes");
        const auto t0 = Clock::now();
        std::this_thread::sleep_for(std::chrono::duration<double>(phase_s));
        const double dt = std::chrono::duration<double>(Clock::now() - t0).count();
        fps = (browser.evaluateNumber("pmv.stats.frames") - f0) / dt;
        bps = (browser.evaluateNumber("pmv.stats.bytes") - b0) / dt;
      });
      result("page_fps", fps);
      result("websocket_bytes_per_s", bps);
      // A snapshot as the page would fetch it, timed in the page.
      // Snapshots fetched by the benchmark itself (the page's own fetch would wait for its
      // busy main thread); the first one also pays for llvmpipe compiling its shaders.
      for (const char* key : {"snapshot_first_1280x800_ms", "snapshot_1280x800_ms"}) {
        const auto t0 = Clock::now();
        const std::string png = httpGet(port, "/snapshot.png?w=1280&h=800");
        result(key, std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
        if (png.compare(1, 3, "PNG") != 0) throw std::runtime_error("the snapshot is no PNG");
        result("snapshot_1280x800_bytes", static_cast<double>(png.size()));
      }
      if (const char* dir = std::getenv("VIEWER_SCREENSHOT_DIR"))
        std::ofstream(std::string(dir) + "/bench_page.png", std::ios::binary)
            << browser.screenshot();
    } else {
      std::cout << "# chromium not installed: the page figures are skipped\n";
    }
    std::remove(mission.c_str());
  } catch (const std::exception& e) {
    std::cerr << "bench_viewer: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
