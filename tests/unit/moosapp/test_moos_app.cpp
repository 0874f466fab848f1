#include <unistd.h>

#include <atomic>
#include <boost/test/unit_test.hpp>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <thread>

#include "CMOOSApp.h"
#include "InProcessComms.h"
#include "MBUtils.h"

namespace {

// A small app whose logic is observed through what it records and posts.
class TestApp : public CMOOSApp {
 public:
  TestApp() {
    Params()
        .add("out_var", out_var, "variable to post the count of mail to")
        .add("gain", gain, 0, 10, "scale factor");
    Interface()
        .subscribes("IN_VAR", "numbers to count")
        .publishes("OUT_VAR", "count of IN_VAR mail so far");
    SetAppSynopsis("Counts mail.");
  }
  std::vector<std::string> log;
  std::vector<std::string> warnings;
  std::vector<double> mail_times;
  std::string out_var = "OUT_VAR";
  double gain = 1;
  int count = 0;
  const MissionReader& reader() const { return m_MissionReader; }

 protected:
  bool OnStartUp() override {
    log.push_back("startup");
    return Register("IN_VAR", 0);
  }
  bool OnConnectToServer() override {
    log.push_back("connect");
    return true;
  }
  bool OnDisconnectFromServer() override {
    log.push_back("disconnect");
    return true;
  }
  bool OnNewMail(MOOSMSG_LIST& mail) override {
    log.push_back("mail:" + std::to_string(mail.size()));
    for (const CMOOSMsg& m : mail) {
      mail_times.push_back(m.GetTime());
      if (m.GetKey() == "IN_VAR") ++count;
    }
    return true;
  }
  bool Iterate() override {
    log.push_back("iterate");
    Notify(out_var, count * gain);
    return true;
  }
  bool OnCommandMsg(CMOOSMsg msg) override {
    log.push_back("command:" + msg.GetString());
    return true;
  }
  void OnConfigWarning(const std::string& w) override { warnings.push_back(w); }
};

const char* kMission = R"(ServerHost = localhost
ServerPort = 9123
MOOSTimeWarp = 100

ProcessConfig = uTest
{
  AppTick   = 10
  CommsTick = 4
  out_var   = COUNT
  gain      = 2
  bogus     = 1
  CatchCommandMessages = true
}
)";

}  // namespace

BOOST_AUTO_TEST_CASE(lifecycle_order_and_mail_before_iterate) {
  TestApp app;
  InProcessComms comms("uTest");
  BOOST_REQUIRE(app.StartUp("uTest", MissionFile::fromString(kMission, "t.moos"), comms));
  BOOST_CHECK(comms.Subscriptions().has("IN_VAR"));
  comms.Connect();
  comms.Deliver("IN_VAR", 1.0, "src", 30.0);
  comms.Deliver("IN_VAR", 2.0, "src", 10.0);
  comms.Deliver("IN_VAR", 3.0, "src", 20.0);
  BOOST_CHECK(app.Step());
  BOOST_REQUIRE_EQUAL(app.log.size(), 4u);
  BOOST_CHECK_EQUAL(app.log[0], "startup");
  BOOST_CHECK_EQUAL(app.log[1], "connect");
  BOOST_CHECK_EQUAL(app.log[2], "mail:3");
  BOOST_CHECK_EQUAL(app.log[3], "iterate");
  BOOST_CHECK((app.mail_times == std::vector<double>{10, 20, 30}));  // sorted by time
  auto posts = comms.PostedTo("COUNT");
  BOOST_REQUIRE_EQUAL(posts.size(), 1u);
  BOOST_CHECK_EQUAL(posts[0].GetDouble(), 6);  // 3 mails x gain 2
  BOOST_CHECK_EQUAL(posts[0].GetSource(), "uTest");

  comms.Disconnect();
  comms.Connect();
  app.Step();
  BOOST_CHECK_EQUAL(app.log[4], "disconnect");
  BOOST_CHECK_EQUAL(app.log[5], "connect");
  BOOST_CHECK_EQUAL(app.log[6], "iterate");
}

BOOST_AUTO_TEST_CASE(configuration_from_the_mission_file) {
  TestApp app;
  InProcessComms comms("uTest");
  BOOST_REQUIRE(app.StartUp("uTest", MissionFile::fromString(kMission, "t.moos"), comms));
  BOOST_CHECK_EQUAL(app.GetAppFreq(), 10);
  BOOST_CHECK_EQUAL(app.GetCommsFreq(), 4);
  BOOST_CHECK_EQUAL(app.GetServerPort(), 9123);
  BOOST_CHECK_EQUAL(GetMOOSTimeWarp(), 100);
  BOOST_CHECK_EQUAL(app.out_var, "COUNT");
  BOOST_CHECK_EQUAL(app.gain, 2);
  BOOST_REQUIRE_EQUAL(app.warnings.size(), 1u);
  BOOST_CHECK_EQUAL(app.warnings[0], "t.moos:11: unknown parameter 'bogus'");
  std::string value;
  BOOST_CHECK(app.reader().GetConfigurationParam("gain", value));
  BOOST_CHECK_EQUAL(value, "2");
  STRING_LIST lines;
  BOOST_CHECK(app.reader().GetConfiguration("uTest", lines));
  BOOST_CHECK_EQUAL(lines.front(), "AppTick=10");
}

BOOST_AUTO_TEST_CASE(command_line_overrides) {
  TestApp app;
  InProcessComms comms("uTest");
  app.SetCommandLine(AppCommandLine::parse(
      std::vector<std::string>{"uTest", "--moos_time_warp=7", "--moos_port=9555",
                               "--moos_name=other", "--moos_app_tick=50"}));
  BOOST_REQUIRE(app.StartUp("uTest", MissionFile::fromString(kMission, "t.moos"), comms));
  BOOST_CHECK_EQUAL(GetMOOSTimeWarp(), 7);
  BOOST_CHECK_EQUAL(app.GetServerPort(), 9555);
  BOOST_CHECK_EQUAL(app.GetMOOSName(), "other");
  BOOST_CHECK_EQUAL(app.GetAppName(), "uTest");
  BOOST_CHECK_EQUAL(app.GetAppFreq(), 10);  // the block's AppTick beats the command line
}

BOOST_AUTO_TEST_CASE(numbers_too_large_for_an_int_are_not_cast) {
  TestApp app;
  InProcessComms comms("uTest");
  app.SetCommandLine(
      AppCommandLine::parse(std::vector<std::string>{"uTest", "--moos_iterate_mode=1e99"}));
  BOOST_REQUIRE(
      app.StartUp("uTest", MissionFile::fromString("ServerPort = 1e99\n", "t.moos"), comms));
  BOOST_CHECK_EQUAL(app.GetServerPort(), 0);  // "not specified"
  BOOST_CHECK_EQUAL(app.GetIterateMode(), 2);

  TestApp other;
  InProcessComms other_comms("uTest");
  other.SetCommandLine(
      AppCommandLine::parse(std::vector<std::string>{"uTest", "--moos_port=99999999999999999999"}));
  BOOST_REQUIRE(other.StartUp("uTest", MissionFile::fromString(kMission, "t.moos"), other_comms));
  BOOST_CHECK_EQUAL(other.GetServerPort(), 0);
}

BOOST_AUTO_TEST_CASE(an_int_parameter_past_int_range_is_clamped) {
  TestApp app;
  InProcessComms comms("uTest");
  BOOST_REQUIRE(app.StartUp(
      "uTest",
      MissionFile::fromString("ProcessConfig = uTest\n{\n  big = 99999999999999\n}\n", "t.moos"),
      comms));
  int big = 0;
  BOOST_CHECK(app.reader().GetConfigurationParam("big", big));
  BOOST_CHECK_EQUAL(big, std::numeric_limits<int>::max());
}

BOOST_AUTO_TEST_CASE(commands_are_routed_to_OnCommandMsg) {
  TestApp app;
  InProcessComms comms("uTest");
  BOOST_REQUIRE(app.StartUp("uTest", MissionFile::fromString(kMission, "t.moos"), comms));
  comms.Connect();
  app.Step();
  BOOST_CHECK(comms.Subscriptions().has("UTEST_CMD"));
  comms.Deliver("UTEST_CMD", std::string("go"));
  app.Step();
  BOOST_CHECK(std::find(app.log.begin(), app.log.end(), "command:go") != app.log.end());
}

BOOST_AUTO_TEST_CASE(status_is_posted_every_two_moos_seconds) {
  TestApp app;
  InProcessComms comms("uTest");
  // MOOSTimeWarp = 100: two MOOS seconds pass in 20 ms.
  BOOST_REQUIRE(app.StartUp("uTest", MissionFile::fromString(kMission, "t.moos"), comms));
  app.Step();
  BOOST_CHECK(comms.PostedTo("UTEST_STATUS").empty());  // not while disconnected
  comms.Connect();
  auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (comms.PostedTo("UTEST_STATUS").size() < 2 && std::chrono::steady_clock::now() < until) {
    app.Step();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  auto status = comms.PostedTo("UTEST_STATUS");
  BOOST_REQUIRE_GE(status.size(), 2u);
  double gap = status[1].GetTime() - status[0].GetTime();
  BOOST_CHECK_GE(gap, 2.0);
  BOOST_CHECK_LT(gap, 2.0 + 100 * 0.5);
  std::string s = status[1].GetString();
  BOOST_TEST_MESSAGE(s);
  BOOST_CHECK(strBegins(s, "AppErrorFlag=false,Uptime="));
  BOOST_CHECK(s.find(",MOOSName=uTest,") != std::string::npos);
  BOOST_CHECK(s.find("Publishing=\"COUNT,UTEST_STATUS,\"") != std::string::npos);
  BOOST_CHECK(strEnds(s, "Subscribing=\"IN_VAR,UTEST_CMD,\""));
  BOOST_CHECK(s.find("memory_kb=") != std::string::npos);

  app.SetAppError(true, "sensor lost");
  until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (comms.PostedTo("UTEST_STATUS").size() < 3 && std::chrono::steady_clock::now() < until) {
    app.Step();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  BOOST_CHECK(strBegins(comms.PostedTo("UTEST_STATUS").back().GetString(),
                        "AppErrorFlag=true,AppErrorReason=sensor lost,Uptime="));
}

BOOST_AUTO_TEST_CASE(main_answers_help_example_interface_version) {
  auto run = [](std::vector<const char*> args, int& code) {
    TestApp app;
    std::ostringstream out;
    std::streambuf* old = std::cout.rdbuf(out.rdbuf());
    code = app.Main(static_cast<int>(args.size()), const_cast<char**>(args.data()), "uTest");
    std::cout.rdbuf(old);
    return out.str();
  };
  int code = -1;
  std::string ex = run({"uTest", "--example"}, code);
  BOOST_CHECK_EQUAL(code, 0);
  BOOST_CHECK(ex.find("uTest Example MOOS Configuration") != std::string::npos);
  BOOST_CHECK(ex.find("ProcessConfig = uTest") != std::string::npos);
  BOOST_CHECK(ex.find("out_var = OUT_VAR") != std::string::npos);
  BOOST_CHECK(ex.find("AppTick") != std::string::npos);

  std::string in = run({"uTest", "-i"}, code);
  BOOST_CHECK(in.find("SUBSCRIPTIONS") != std::string::npos);
  BOOST_CHECK(in.find("IN_VAR") != std::string::npos);
  BOOST_CHECK(in.find("OUT_VAR") != std::string::npos);

  std::string help = run({"uTest", "m.moos", "uAlias", "-h"}, code);
  BOOST_CHECK(help.find("Usage: uAlias file.moos [OPTIONS]") != std::string::npos);
  BOOST_CHECK(help.find("Counts mail.") != std::string::npos);
  BOOST_CHECK(help.find("gain  (double [0,10], default 1)") != std::string::npos);
  BOOST_CHECK(help.find("--alias=") != std::string::npos);

  std::string v = run({"uTest", "-v"}, code);
  BOOST_CHECK(v.find("moosivp") != std::string::npos);

  std::streambuf* old_err = std::cerr.rdbuf(nullptr);  // silence the usage text
  run({"uTest"}, code);
  std::cerr.rdbuf(old_err);
  BOOST_CHECK_NE(code, 0);  // no mission file
}

namespace {

class PacedApp : public CMOOSApp {
 public:
  std::atomic<int> iterations{0};
  std::atomic<bool> quit_seen{false};

 protected:
  bool Iterate() override {
    ++iterations;
    return true;
  }
  void OnQuit() override { quit_seen = true; }
};

}  // namespace

BOOST_AUTO_TEST_CASE(run_paces_iterate_at_apptick_and_quits_on_request) {
  std::string path = "/tmp/moosivp-paced-" + std::to_string(::getpid()) + ".moos";
  {
    std::ofstream f(path);
    f << "MOOSTimeWarp = 1\nProcessConfig = uPaced\n{\n  AppTick = 50\n}\n";
  }
  PacedApp app;
  app.SetCommandLine(AppCommandLine::parse(std::vector<std::string>{"uPaced", "--moos_no_comms"}));
  std::thread runner([&] { BOOST_CHECK(app.Run("uPaced", path)); });
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  app.RequestQuit();
  runner.join();
  std::remove(path.c_str());
  BOOST_TEST_MESSAGE("iterations in 0.5 s at 50 Hz: " << app.iterations);
  BOOST_CHECK_GE(app.iterations.load(), 15);
  BOOST_CHECK_LE(app.iterations.load(), 30);
  BOOST_CHECK(app.quit_seen);
}
