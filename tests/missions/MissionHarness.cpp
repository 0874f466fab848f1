#include "MissionHarness.h"

#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "MOOSTime.h"

namespace fs = std::filesystem;
using moos::test::TestProcess;
using moos::test::WireTestClient;

namespace mission_test {

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

std::string sourceDir() { return env("MOOSIVP_SOURCE"); }

std::string fixtureDir(const std::string& mission) {
  return env("MOOSIVP_SHARED") + "/fixtures/missions/" + mission;
}

TempDir::TempDir() {
  std::string tmpl = (fs::temp_directory_path() / "mission_test.XXXXXX").string();
  if (!mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
  path = tmpl;
}

TempDir::~TempDir() {
  if (std::getenv("KEEP_MISSION_DIRS") == nullptr) {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
}

StopGuard::~StopGuard() {
  if (process.running()) process.stop(15, 20);
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int freePort() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof addr;
  const bool ok = fd >= 0 && ::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0 &&
                  ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) == 0;
  if (fd >= 0) ::close(fd);
  BOOST_REQUIRE_MESSAGE(ok, "no free port");
  return ntohs(addr.sin_port);
}

std::string copyFixtureMission(const std::string& mission, const std::string& dir,
                               const std::vector<std::string>& left_out) {
  std::string moos_name;
  for (const auto& e : fs::directory_iterator(fixtureDir(mission))) {
    const fs::path to = fs::path(dir) / e.path().filename();
    if (e.path().extension() != ".moos") {
      fs::copy_file(e.path(), to);
      continue;
    }
    moos_name = e.path().filename().string();
    std::ifstream in(e.path());
    std::ofstream out(to);
    std::string line;
    while (std::getline(in, line)) {
      bool drop = false;
      for (const std::string& program : left_out)
        drop = drop ||
               (line.find("Run") != std::string::npos && line.find(program) != std::string::npos);
      if (!drop) out << line << "\n";
    }
  }
  BOOST_REQUIRE_MESSAGE(!moos_name.empty(), "no .moos file in fixture " << mission);
  return moos_name;
}

std::unique_ptr<TestProcess> startAntler(const std::string& dir, const std::string& moos_file,
                                         const std::string& warp, int port,
                                         const std::string& community) {
  return std::make_unique<TestProcess>(
      "/bin/sh", std::vector<std::string>{
                     "-c", "cd '" + dir + "' && exec '" + moos::test::binaryPath("pAntler") + "' " +
                               moos_file + " --MOOSTimeWarp=" + warp + " --ServerPort=" +
                               std::to_string(port) + " --Community=" + community});
}

std::unique_ptr<WireTestClient> connectTo(int port, const std::string& name) {
  const double end = MOOSLocalTime() + 20;
  while (MOOSLocalTime() < end) {
    try {
      auto c = std::make_unique<WireTestClient>(port);
      CMOOSMsg w = c->handshake(name);
      if (w.GetKey() != "POISON") return c;
    } catch (const std::exception&) {
    }
    usleep(100000);  // the DB is starting: nothing to wait on but time
  }
  BOOST_FAIL("could not connect to the MOOSDB on port " << port);
  return nullptr;
}

bool waitFor(WireTestClient& c, const std::function<bool(const CMOOSMsg&)>& done,
             double timeout_s) {
  const double end = MOOSLocalTime() + timeout_s;
  double last_beat = 0;
  while (MOOSLocalTime() < end) {
    // A client that stays silent is dropped by the DB, as a real client's comms tick keeps
    // it alive.
    if (MOOSLocalTime() - last_beat > 0.2) {
      c.timing();
      last_beat = MOOSLocalTime();
    }
    auto packet = c.receivePacket(0.1);
    if (!packet) {
      if (c.closed()) {
        BOOST_TEST_MESSAGE("the MOOSDB closed the test's connection");
        return false;
      }
      continue;
    }
    for (const CMOOSMsg& m : *packet)
      if (done(m)) return true;
  }
  return false;
}

void poke(const std::string& mission_file, const std::vector<std::string>& pairs) {
  std::vector<std::string> args{mission_file};
  args.insert(args.end(), pairs.begin(), pairs.end());
  TestProcess p("uPokeDB", args);
  auto status = p.waitExit(20);
  BOOST_REQUIRE_MESSAGE(status && WIFEXITED(*status) && WEXITSTATUS(*status) == 0,
                        "uPokeDB failed: " << p.output() << p.errorOutput());
}

std::string findAlog(const std::string& dir, const std::string& prefix) {
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().extension() == ".alog" && e.path().filename().string().rfind(prefix, 0) == 0)
      return e.path().string();
  return "";
}

std::vector<LogEntry> readLog(const std::string& alog, const std::vector<std::string>& vars) {
  std::vector<std::string> args{alog};
  args.insert(args.end(), vars.begin(), vars.end());
  args.insert(args.end(), {"-s", "-q", "--format=time:var:val"});
  TestProcess grep("aloggrep", args);
  BOOST_REQUIRE(grep.waitExit(60).has_value());
  std::vector<LogEntry> out;
  std::istringstream in(grep.output());
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    LogEntry e;
    if (!(ls >> e.time >> e.var)) continue;
    std::getline(ls, e.val);
    const auto b = e.val.find_first_not_of(" \t");
    const auto t = e.val.find_last_not_of(" \t");
    e.val = b == std::string::npos ? "" : e.val.substr(b, t - b + 1);
    out.push_back(e);
  }
  return out;
}

double dist(Point a, Point b) { return std::hypot(a.x - b.x, a.y - b.y); }

Point parsePoint(const std::string& s) {
  Point p;
  const auto comma = s.find(',');
  BOOST_REQUIRE_MESSAGE(comma != std::string::npos, "not a point: " << s);
  p.x = std::stod(s.substr(0, comma));
  p.y = std::stod(s.substr(comma + 1));
  return p;
}

std::string launchScript(const std::string& mission) {
  return sourceDir() + "/missions/" + mission + "/launch.sh";
}

std::string runLaunch(const std::string& mission, const std::string& dir, const std::string& warp,
                      double timeout_s, const std::vector<std::string>& extra) {
  std::vector<std::string> args{launchScript(mission), warp, "--nogui", "--dir=" + dir};
  args.insert(args.end(), extra.begin(), extra.end());
  TestProcess launch("/bin/bash", args);
  StopGuard guard{launch};
  auto status = launch.waitExit(timeout_s);
  BOOST_REQUIRE_MESSAGE(status.has_value(), mission << "/launch.sh " << warp << " did not end in "
                                                    << timeout_s << " s");
  const std::string out = launch.output();
  BOOST_TEST_MESSAGE(out);
  BOOST_CHECK_MESSAGE(WIFEXITED(*status) && WEXITSTATUS(*status) == 0,
                      mission << "/launch.sh " << warp << ": " << out << launch.errorOutput());
  return out;
}

std::vector<Point> track(const std::vector<LogEntry>& log) {
  std::vector<Point> out;
  bool have_x = false;
  double x = 0;
  for (const LogEntry& e : log) {
    if (e.var == "NAV_X") {
      x = std::stod(e.val);
      have_x = true;
    } else if (e.var == "NAV_Y" && have_x) {
      out.push_back({x, std::stod(e.val)});
    }
  }
  return out;
}

const std::vector<std::string> kGradedRunVars = {
    "WPT_HIT",        "WPT_HIT_POS", "RETURN_HOME_POS", "IVPHELM_STATE",
    "MISSION_RESULT", "BHV_ERROR",   "RETURN",          "DEPLOY"};

void checkGradedRun(const std::vector<LogEntry>& log, const std::vector<std::string>& expected,
                    size_t expected_homecomings) {
  std::vector<std::string> hits;
  std::string last_hit;
  size_t homecomings = 0;
  std::vector<double> home_times;
  for (const LogEntry& e : log)
    if (e.var == "RETURN_HOME_POS") home_times.push_back(e.time);
  std::string helm_state, result;
  for (const LogEntry& e : log) {
    if (e.var == "WPT_HIT") {
      last_hit = e.val;
      hits.push_back(e.val);
    } else if (e.var == "WPT_HIT_POS") {
      BOOST_REQUIRE(!last_hit.empty());
      const double d = dist(parsePoint(last_hit), parsePoint(e.val));
      BOOST_TEST_MESSAGE("hit " << hits.size() << ": " << last_hit << " at " << e.val);
      BOOST_CHECK_MESSAGE(d <= 10.0 + 1e-6, "hit " << hits.size() << " (" << last_hit << ") " << d
                                                   << " m away (slip radius 10)");
    } else if (e.var == "RETURN_HOME_POS") {
      ++homecomings;
      const double d = dist(Point{0, 0}, parsePoint(e.val));
      BOOST_CHECK_MESSAGE(d <= 8.0 + 1e-6, "home at " << e.val << ", " << d << " m from (0,0)");
    } else if (e.var == "IVPHELM_STATE") {
      helm_state = e.val;
    } else if (e.var == "MISSION_RESULT") {
      result = e.val;
    } else if (e.var == "BHV_ERROR") {
      // In the iteration where the return completes, a mission whose depth behaviors run in
      // every mode decides depth alone (the completed waypoint posts no function), and the
      // helm reports the missing course and speed, as the original does (guide 18.7).
      const bool completion_artifact =
          e.val.rfind("MissingDecVars", 0) == 0 &&
          std::any_of(home_times.begin(), home_times.end(),
                      [&](double t) { return std::fabs(e.time - t) < 0.5; });
      if (!completion_artifact) BOOST_ERROR("BHV_ERROR: " << e.val);
    }
  }
  BOOST_TEST(hits == expected, boost::test_tools::per_element());
  BOOST_TEST(homecomings == expected_homecomings);
  BOOST_TEST(helm_state == "DRIVE");
  BOOST_TEST(result == "pass");
}

void noBehaviorErrors(const std::vector<LogEntry>& log, double until) {
  for (const LogEntry& e : log)
    if (e.var == "BHV_ERROR" && e.time < until) BOOST_ERROR("BHV_ERROR: " << e.val);
}

FixtureRun::FixtureRun(const std::string& mission, const std::string& warp,
                       const std::vector<std::string>& left_out)
    : moos_file(copyFixtureMission(mission, dir.path, left_out)),
      port(freePort()),
      antler(
          startAntler(dir.path, moos_file, warp, port, mission + "_" + std::to_string(getpid()))),
      guard{*antler},
      op(connectTo(port, "fixture_test_operator")) {}

void FixtureRun::deploy() {
  op->registerVar("IVPHELM_STATE");
  BOOST_REQUIRE_MESSAGE(waitFor(
                            *op,
                            [](const CMOOSMsg& m) {
                              return m.GetKey() == "IVPHELM_STATE" && m.GetString() == "PARK";
                            },
                            30),
                        "the helm never reported PARK");
  poke(launched(), {"DEPLOY=true", "MOOS_MANUAL_OVERRIDE=false", "RETURN=false"});
}

bool FixtureRun::waitForValue(const std::string& var, const std::string& value, double timeout_s) {
  op->registerVar(var);
  return waitFor(
      *op, [&](const CMOOSMsg& m) { return m.GetKey() == var && m.GetAsString() == value; },
      timeout_s);
}

std::vector<LogEntry> FixtureRun::finish(const std::vector<std::string>& vars) {
  op.reset();
  antler->stop(15, 15);
  const std::string alog = findAlog(dir.path);
  BOOST_REQUIRE_MESSAGE(!alog.empty(), "no .alog in " << dir.path);
  return readLog(alog, vars);
}

std::string referenceAlog(const std::string& mission, const std::string& dir) {
  const fs::path folder = fs::path(env("MOOSIVP_SHARED")) / "fixtures" / "logs" / mission;
  std::string packed;
  for (const auto& e : fs::directory_iterator(folder)) {
    const std::string name = e.path().filename().string();
    if (name.size() > 8 && name.compare(name.size() - 8, 8, ".alog.gz") == 0) packed = e.path();
  }
  BOOST_REQUIRE_MESSAGE(!packed.empty(), "no .alog.gz in " << folder);
  const std::string out = dir + "/" + mission + "_reference.alog";
  TestProcess gunzip("/bin/sh", {"-c", "exec gzip -dc '" + packed + "' > '" + out + "'"});
  const auto status = gunzip.waitExit(60);
  BOOST_REQUIRE_MESSAGE(status && WIFEXITED(*status) && WEXITSTATUS(*status) == 0,
                        "cannot unpack " << packed);
  return out;
}

}  // namespace mission_test
