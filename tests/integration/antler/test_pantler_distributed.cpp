// Distributed pAntler (essentials.md §3.7) as a user runs it: our MOOSDB on a free port, a
// primary whose mission keeps one stand-in app for itself and gives one to drone1, and the
// headless drone `pAntler 127.0.0.1 PORT drone1` in its own working folder.
#include <algorithm>
#include <boost/test/unit_test.hpp>
#include <cstdlib>
#include <memory>

#include "MOOSDBProcess.h"
#include "PantlerFixture.h"
#include "TestProcess.h"
#include "WireTestClient.h"

using moos::test::MOOSDBProcess;
using moos::test::TestProcess;
using namespace antler_test;

namespace {

std::string distributedMission(int port, const std::string& extra_antler_lines = "") {
  return "ServerHost = 127.0.0.1\n"
         "ServerPort = " + std::to_string(port) + "\n"
         "Community  = alpha   // comments do not travel\n"
         "\n"
         "ProcessConfig = ANTLER\n"
         "{\n"
         "  MSBetweenLaunches = 50\n"
         "  EnableDistributed = true\n" +
         extra_antler_lines +
         "  Run = pFakeA @ NewConsole = false\n"
         "  Run = pFakeB @ NewConsole = false, AntlerID = drone1 ~ pFakeB_d1\n"
         "  Run = pFakeB @ NewConsole = false, AntlerID = drone2 ~ pFakeB_d2\n"
         "}\n";
}

// The drone runs in `dir` (it writes runtime_<stamp>.moos there), through a shell that
// execs it, so the TestProcess PID is the drone's. With `netns` it runs in that network
// namespace (`ip netns exec` execs too).
std::unique_ptr<TestProcess> startDrone(const Community& c, const fs::path& dir, int port,
                                        const std::string& host = "127.0.0.1",
                                        const std::string& netns = "") {
  fs::create_directories(dir);
  std::string command = "cd '" + dir.string() + "' && exec '" +
                        moos::test::binaryPath("pAntler") + "' " + host + " " +
                        std::to_string(port) + " drone1";
  if (netns.empty())
    return std::make_unique<TestProcess>("/bin/sh", std::vector<std::string>{"-c", command},
                                         c.env());
  return std::make_unique<TestProcess>(
      "/bin/ip", std::vector<std::string>{"netns", "exec", netns, "/bin/sh", "-c", command},
      c.env());
}

// A second "host": a network namespace joined to this one by a veth pair, 10.213.N.1 here
// and 10.213.N.2 there. Everything it creates is deleted again; ok() is false if `ip netns`
// is not permitted.
class DroneHost {
 public:
  DroneHost() {
    const std::string id = std::to_string(getpid() % 100000);
    const std::string net = "10.213." + std::to_string(getpid() % 200 + 20);
    name_ = "antler_test_" + id;
    veth_ = "antv" + id;
    here_ = net + ".1";
    if (!sh("ip netns add " + name_)) return;
    created_ = true;
    ok_ = sh("ip link add " + veth_ + " type veth peer name " + veth_ + "d") &&
          sh("ip link set " + veth_ + "d netns " + name_) &&
          sh("ip addr add " + here_ + "/30 dev " + veth_) && sh("ip link set " + veth_ + " up") &&
          sh("ip netns exec " + name_ + " ip addr add " + net + ".2/30 dev " + veth_ + "d") &&
          sh("ip netns exec " + name_ + " ip link set " + veth_ + "d up") &&
          sh("ip netns exec " + name_ + " ip link set lo up");
  }
  ~DroneHost() {
    if (!created_) return;
    sh("ip link del " + veth_);  // takes the peer in the namespace with it
    sh("ip netns del " + name_);
  }
  bool ok() const { return ok_; }
  const std::string& name() const { return name_; }
  const std::string& primaryAddress() const { return here_; }

 private:
  static bool sh(const std::string& command) {
    return std::system((command + " >/dev/null 2>&1").c_str()) == 0;
  }
  std::string name_, veth_, here_;
  bool created_ = false;
  bool ok_ = false;
};

std::vector<fs::path> runtimeFiles(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().filename().string().rfind("runtime__", 0) == 0) files.push_back(e.path());
  return files;
}

bool hasStatus(const std::vector<CMOOSMsg>& mail, const std::string& status) {
  return std::any_of(mail.begin(), mail.end(), [&](const CMOOSMsg& m) {
    return m.GetKey() == "ANTLER_STATUS" && m.GetString() == status;
  });
}

// Whether `later` appears in `text` after `first`.
bool followedBy(const std::string& text, const std::string& first, const std::string& later) {
  size_t at = text.find(first);
  return at != std::string::npos && text.find(later, at) != std::string::npos;
}

}  // namespace

BOOST_AUTO_TEST_CASE(primary_hands_a_run_line_to_the_drone_and_the_drone_outlives_the_db) {
  Community c;
  auto db = std::make_unique<MOOSDBProcess>();
  c.writeMission(distributedMission(db->port()));
  fs::path drone_dir = c.root / "drone";
  auto drone = startDrone(c, drone_dir, db->port());
  BOOST_REQUIRE(drone->waitForOutput("Speak to me Monarch....", 10));
  BOOST_TEST(drone->output().find("This is headless Antler called \"drone1\"\n") !=
             std::string::npos);
  BOOST_TEST(drone->output().find("Waiting for mission file from 127.0.0.1:" +
                                  std::to_string(db->port())) != std::string::npos);

  TestProcess primary("pAntler", {c.mission.string()}, c.env());
  // The primary starts only its own line; the drone only the line naming it.
  BOOST_REQUIRE(waitFor([&] { return c.find("pFakeA") && c.find("pFakeB_d1"); }, 10));
  BOOST_REQUIRE(primary.waitForOutput("   [rmt] Process pFakeB has Launched (by drone1)", 10));
  BOOST_TEST(!c.find("pFakeB_d2").has_value());
  BOOST_TEST(c.started().size() == 2u);
  BOOST_TEST(primary.output().find("|***** Propagate *****|\n") != std::string::npos);

  // The drone's app runs on the runtime copy in the drone's folder: comments gone, the
  // ANTLERFILTER line taken off.
  Started remote = *c.find("pFakeB_d1");
  BOOST_REQUIRE(remote.argv.size() >= 3u);
  BOOST_TEST(remote.argv[1].rfind("runtime__", 0) == 0);
  BOOST_TEST(remote.argv[1].find(".moos") == remote.argv[1].size() - 5);
  std::vector<fs::path> files = runtimeFiles(drone_dir);
  BOOST_REQUIRE(files.size() == 1u);
  BOOST_TEST(files[0].filename().string() == remote.argv[1]);
  std::string runtime = readFile(files[0]);
  BOOST_TEST(runtime.find("Community  = alpha\n") != std::string::npos);
  BOOST_TEST(runtime.find("comments") == std::string::npos);
  BOOST_TEST(runtime.find("ANTLERFILTER") == std::string::npos);
  // The size the primary reports is what it sent: the empty filter line plus this text.
  BOOST_TEST(primary.output().find("Monarch published thinned mission file [" +
                                   std::to_string(runtime.size() + 14) + " bytes]") !=
             std::string::npos);
  BOOST_TEST(runtime.find("Run = pFakeB @ NewConsole = false, AntlerID = drone1 ~ pFakeB_d1\n") !=
             std::string::npos);

  // Losing the DB stops the drone's app; the drone itself waits for the next mission.
  pid_t local = c.find("pFakeA")->pid;
  db.reset();
  BOOST_TEST(waitFor([&] { return processGone(remote.pid); }, 10));
  BOOST_TEST(c.find("pFakeB_d1")->got_sigterm);
  BOOST_TEST(waitFor(
      [&] {
        return followedBy(drone->output(), "; stopping the mission", "Speak to me Monarch....");
      },
      5));
  BOOST_TEST(drone->running());
  BOOST_TEST(!processGone(local));  // the primary's own app is the primary's business

  primary.stop();
  BOOST_TEST(processGone(local));
  BOOST_TEST(drone->running());
  BOOST_TEST(WIFEXITED(drone->stop()));
  for (const Started& s : c.started()) BOOST_TEST(processGone(s.pid));
}

BOOST_AUTO_TEST_CASE(a_new_mission_file_restarts_the_drone_with_a_growing_filter) {
  Community c;
  MOOSDBProcess db;
  fs::path drone_dir = c.root / "drone";
  auto drone = startDrone(c, drone_dir, db.port());
  BOOST_REQUIRE(drone->waitForOutput("Speak to me Monarch....", 10));

  moos::test::WireTestClient monarch(db.port());
  BOOST_REQUIRE(monarch.handshake("Antler{}").GetMsgType() == 'W');
  monarch.registerVar("ANTLER_STATUS");
  // Not distributed: the drone runs every line the filter lets through.
  const std::string mission =
      "ProcessConfig = ANTLER\n{\nMSBetweenLaunches = 50\n"
      "Run = pFakeA @ NewConsole = false\nRun = pFakeB @ NewConsole = false\n}\n";
  monarch.notify("MISSION_FILE", "ANTLERFILTER:pFakeA \n" + mission);
  auto launched = monarch.collect(
      [](const CMOOSMsg& m) {
        return m.GetString() == "Action=Launched,Process=pFakeA,AntlerID=drone1";
      },
      10);
  BOOST_REQUIRE(hasStatus(launched, "Action=Launched,Process=pFakeA,AntlerID=drone1"));
  BOOST_REQUIRE(waitFor([&] { return c.find("pFakeA").has_value(); }, 5));
  pid_t first = c.find("pFakeA")->pid;
  BOOST_TEST(!c.find("pFakeB").has_value());

  // A second mission stops the first app and widens the filter to both.
  monarch.notify("MISSION_FILE", "antlerfilter: pFakeB\n" + mission);
  BOOST_REQUIRE(waitFor([&] { return c.started().size() == 3u; }, 10));
  BOOST_TEST(processGone(first));
  std::vector<CMOOSMsg> more = monarch.collect(
      [](const CMOOSMsg& m) {
        return m.GetString() == "Action=Launched,Process=pFakeB,AntlerID=drone1";
      },
      10);
  BOOST_TEST(hasStatus(more, "Action=Quit,Process=pFakeA,AntlerID=drone1"));
  BOOST_TEST(hasStatus(more, "Action=Launched,Process=pFakeB,AntlerID=drone1"));
  BOOST_TEST(c.find("pFakeB").has_value());

  // SIGTERM ends the drone and everything it started.
  BOOST_TEST(WIFEXITED(drone->stop()));
  for (const Started& s : c.started()) BOOST_TEST(processGone(s.pid));
}

BOOST_AUTO_TEST_CASE(a_drone_on_another_host_takes_its_line_and_drops_it_with_the_db) {
  DroneHost host;
  if (!host.ok()) {
    BOOST_TEST_MESSAGE("skipped: cannot create a network namespace (ip netns)");
    return;
  }
  Community c;
  auto db = std::make_unique<MOOSDBProcess>();
  c.writeMission(distributedMission(db->port()));
  auto drone = startDrone(c, c.root / "drone", db->port(), host.primaryAddress(), host.name());
  BOOST_REQUIRE(drone->waitForOutput("Speak to me Monarch....", 10));
  TestProcess primary("pAntler", {c.mission.string()}, c.env());
  BOOST_REQUIRE(primary.waitForOutput("   [rmt] Process pFakeB has Launched (by drone1)", 10));
  BOOST_REQUIRE(waitFor([&] { return c.find("pFakeB_d1").has_value(); }, 5));
  pid_t remote = c.find("pFakeB_d1")->pid;

  db.reset();
  BOOST_TEST(waitFor([&] { return processGone(remote); }, 10));
  BOOST_TEST(drone->waitForOutput("; stopping the mission", 5));
  BOOST_TEST(drone->running());
  primary.stop();
  BOOST_TEST(WIFEXITED(drone->stop()));
  for (const Started& s : c.started()) BOOST_TEST(processGone(s.pid));
}

BOOST_AUTO_TEST_CASE(kill_on_db_disconnect_false_keeps_the_drone_mission_running) {
  Community c;
  auto db = std::make_unique<MOOSDBProcess>();
  auto drone = startDrone(c, c.root / "drone", db->port());
  BOOST_REQUIRE(drone->waitForOutput("Speak to me Monarch....", 10));
  {
    moos::test::WireTestClient monarch(db->port());
    BOOST_REQUIRE(monarch.handshake("Antler{}").GetMsgType() == 'W');
    monarch.notify("MISSION_FILE",
                   "ANTLERFILTER:\nProcessConfig = ANTLER\n{\nMSBetweenLaunches = 50\n"
                   "EnableDistributed = true\nKillOnDBDisconnect = false\n"
                   "Run = pFakeA @ AntlerID = Drone1\n}\n");
    BOOST_REQUIRE(waitFor([&] { return c.find("pFakeA").has_value(); }, 10));
  }
  pid_t app = c.find("pFakeA")->pid;
  db.reset();
  BOOST_REQUIRE(drone->waitForOutput("KillOnDBDisconnect = false, the mission keeps running", 10));
  BOOST_TEST(!processGone(app));
  BOOST_TEST(!c.find("pFakeA")->got_sigterm);
  // Its own shutdown still takes the app along.
  BOOST_TEST(WIFEXITED(drone->stop()));
  BOOST_TEST(processGone(app));
}
