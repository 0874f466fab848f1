#include <sys/wait.h>

#include <algorithm>
#include <boost/test/unit_test.hpp>
#include <csignal>
#include <cstdio>

#include "AppCast.h"
#include "ClientFixture.h"
#include "MOOSDBProcess.h"
#include "MOOSTime.h"
#include "TestProcess.h"

using moos::test::collectUntil;
using moos::test::countKey;
using moos::test::startClient;
using moos::test::waitFor;

namespace {

// The app's mission file, pointing at `port`; removed with the object.
struct AppMission {
  explicit AppMission(int port, const std::string& block_extra = "") {
    path = moos::test::writeTempFile(
        "ServerHost = 127.0.0.1\nServerPort = " + std::to_string(port) +
            "\nCommunity = lifecycle\nTERM_REPORTING = true\n"
            "\nProcessConfig = uClientTestApp\n{\n  AppTick = 20\n  term_report_interval = 0\n"
            "  bogus_param = 3\n" +
            block_extra + "}\n",
        ".moos");
  }
  ~AppMission() { std::remove(path.c_str()); }
  std::string path;
};

// A DB, the test app started on it through its mission file, and a connected probe client.
struct AppOnDB {
  explicit AppOnDB(const std::string& block_extra = "")
      : mission(db.port(), block_extra),
        app("uClientTestApp", {mission.path}),
        probe(startClient("probe", db.port())) {
    BOOST_REQUIRE(probe->WaitUntilConnected(5));
  }
  moos::test::MOOSDBProcess db{{}, "Community = lifecycle\n"};
  AppMission mission;
  moos::test::TestProcess app;
  std::unique_ptr<MOOSAsyncCommClient> probe;
};

const CMOOSMsg* find(const MOOSMSG_LIST& mail, const std::string& key) {
  for (const CMOOSMsg& m : mail)
    if (m.GetKey() == key) return &m;
  return nullptr;
}

size_t position(const std::string& text, const std::string& what) {
  size_t p = text.find(what);
  BOOST_TEST_INFO("looking for " << what);
  BOOST_CHECK(p != std::string::npos);
  return p;
}

}  // namespace

BOOST_AUTO_TEST_CASE(lifecycle_order_mail_before_iterate_and_status) {
  AppOnDB on_db;
  auto& [db, mission, app, probe] = on_db;
  probe->Register("OUT_VAR", 0);
  probe->Register("OUT_STR", 0);
  probe->Register("UCLIENTTESTAPP_STATUS", 0);
  probe->Register("UCLIENTTESTAPP_ITER_GAP", 0);
  BOOST_REQUIRE(app.waitForOutput("EVENT connect", 10, true));

  MOOSMSG_LIST mail;
  BOOST_REQUIRE(collectUntil(*probe, mail, [&](const MOOSMSG_LIST& m) {
    probe->Notify("IN_VAR", 21.0);
    probe->Notify("IN_STR", "hi");
    return find(m, "OUT_VAR") && find(m, "OUT_STR");
  }));
  BOOST_CHECK_EQUAL(find(mail, "OUT_VAR")->GetDouble(), 42);
  BOOST_CHECK_EQUAL(find(mail, "OUT_STR")->GetString(), "echo:hi");
  BOOST_CHECK_EQUAL(find(mail, "OUT_VAR")->GetSource(), "uClientTestApp");

  std::string log = app.errorOutput();
  size_t startup = position(log, "EVENT startup");
  size_t connect = position(log, "EVENT connect");
  size_t got = position(log, "EVENT mail IN_VAR");
  size_t iterate = position(log, "EVENT iterate-with-mail");
  BOOST_CHECK_LT(startup, connect);
  BOOST_CHECK_LT(connect, got);
  BOOST_CHECK_LT(got, iterate);
  BOOST_CHECK(log.find("config warning") == std::string::npos);  // appcasting app: in the cast

  BOOST_REQUIRE(collectUntil(
      *probe, mail, [](const MOOSMSG_LIST& m) { return countKey(m, "UCLIENTTESTAPP_STATUS") > 0; },
      6));
  std::string status = find(mail, "UCLIENTTESTAPP_STATUS")->GetString();
  BOOST_TEST_MESSAGE(status);
  BOOST_CHECK(status.rfind("AppErrorFlag=false,Uptime=", 0) == 0);
  BOOST_CHECK(status.find("MOOSName=uClientTestApp") != std::string::npos);
  BOOST_CHECK(status.find("OUT_VAR,") != std::string::npos);
  BOOST_CHECK(status.find("Subscribing=\"APPCAST_REQ,IN_STR,IN_VAR,\"") != std::string::npos);
  const CMOOSMsg* gap = find(mail, "UCLIENTTESTAPP_ITER_GAP");
  BOOST_REQUIRE(gap);
  BOOST_CHECK_GT(gap->GetDouble(), 0.5);
  BOOST_CHECK_LT(gap->GetDouble(), 3.0);
}

BOOST_AUTO_TEST_CASE(appcast_after_appcast_req_matches_the_terminal) {
  AppOnDB on_db;
  auto& [db, mission, app, probe] = on_db;
  probe->Register("APPCAST", 0);
  BOOST_REQUIRE(app.waitForOutput("EVENT connect", 10, true));
  // The first few appcasts go out unasked (discovery); after them, silence.
  MOOSMSG_LIST mail;
  collectUntil(
      *probe, mail, [](const MOOSMSG_LIST&) { return false; }, 1.0);
  mail.clear();
  collectUntil(
      *probe, mail, [](const MOOSMSG_LIST&) { return false; }, 0.5);
  BOOST_CHECK_EQUAL(countKey(mail, "APPCAST"), 0u);

  probe->Notify("APPCAST_REQ",
                "node=lifecycle,app=uClientTestApp,duration=3.0,key=probe:app,thresh=any");
  BOOST_REQUIRE(collectUntil(*probe, mail,
                             [](const MOOSMSG_LIST& m) { return countKey(m, "APPCAST") >= 2; }));
  auto cast = AppCast::fromString(find(mail, "APPCAST")->GetString());
  BOOST_REQUIRE(cast);
  BOOST_CHECK_EQUAL(cast->getProcName(), "uClientTestApp");
  BOOST_CHECK_EQUAL(cast->getNodeName(), "lifecycle");
  BOOST_CHECK_GT(cast->getIteration(), 3u);
  BOOST_CHECK(cast->getMessages().rfind("Mail received: ", 0) == 0);
  BOOST_REQUIRE_EQUAL(cast->getConfigWarnings().size(), 1u);
  BOOST_CHECK_EQUAL(cast->getConfigWarnings()[0],
                    mission.path + ":10: unknown parameter 'bogus_param'");
  // The terminal shows exactly the published report.
  BOOST_REQUIRE(
      waitFor([&] { return app.output().find(cast->getFormattedString()) != std::string::npos; }));
}

BOOST_AUTO_TEST_CASE(app_reconnects_after_db_restart) {
  auto db = std::make_unique<moos::test::MOOSDBProcess>(std::vector<std::string>{},
                                                        "Community = lifecycle\n");
  int port = db->port();
  AppMission mission(port);
  moos::test::TestProcess app("uClientTestApp", {mission.path});
  BOOST_REQUIRE(app.waitForOutput("EVENT connect", 10, true));
  db.reset();
  BOOST_REQUIRE(app.waitForOutput("EVENT disconnect", 10, true));
  db = std::make_unique<moos::test::MOOSDBProcess>(
      std::vector<std::string>{"--moos_port=" + std::to_string(port)}, "Community = lifecycle\n");
  BOOST_REQUIRE(waitFor(
      [&] {
        std::string log = app.errorOutput();
        return log.find("EVENT connect") != log.rfind("EVENT connect");
      },
      10));
  auto probe = startClient("probe", port);
  BOOST_REQUIRE(probe->WaitUntilConnected(5));
  probe->Register("OUT_VAR", 0);
  MOOSMSG_LIST mail;
  BOOST_CHECK(collectUntil(*probe, mail, [&](const MOOSMSG_LIST& m) {
    probe->Notify("IN_VAR", 5.0);
    return find(m, "OUT_VAR") != nullptr;
  }));
  BOOST_CHECK(app.running());
}

BOOST_AUTO_TEST_CASE(time_warp_and_alias_from_the_command_line) {
  moos::test::MOOSDBProcess db({"--moos_time_warp=10"}, "Community = lifecycle\n");
  AppMission mission(db.port());
  // Second argument = run alias; the block is then looked up under it (none here).
  moos::test::TestProcess app("uClientTestApp", {mission.path, "uWarped", "--MOOSTimeWarp=10"});
  SetMOOSTimeWarp(10);
  auto probe = startClient("probe", db.port());
  BOOST_REQUIRE(probe->WaitUntilConnected(5));
  probe->Register("OUT_VAR", 0);
  probe->Register("UWARPED_STATUS", 0);
  MOOSMSG_LIST mail;
  BOOST_REQUIRE(collectUntil(
      *probe, mail,
      [&](const MOOSMSG_LIST& m) {
        probe->Notify("IN_VAR", 1.0);
        return find(m, "OUT_VAR") && find(m, "UWARPED_STATUS");
      },
      10));
  BOOST_CHECK_CLOSE(find(mail, "OUT_VAR")->GetTime() / MOOSRealTime(), 10.0, 0.01);
  BOOST_CHECK_EQUAL(find(mail, "OUT_VAR")->GetSource(), "uWarped");
  SetMOOSTimeWarp(1);
}

BOOST_AUTO_TEST_CASE(a_mail_flood_neither_loses_mail_nor_stops_iterate) {
  AppOnDB on_db;
  auto& [db, mission, app, probe] = on_db;
  probe->Register("OUT_VAR", 0);
  probe->Register("UCLIENTTESTAPP_ITER_GAP", 0);
  BOOST_REQUIRE(app.waitForOutput("EVENT connect", 10, true));
  MOOSMSG_LIST mail;
  BOOST_REQUIRE(collectUntil(*probe, mail, [&](const MOOSMSG_LIST& m) {
    probe->Notify("IN_VAR", -1.0);
    return find(m, "OUT_VAR") != nullptr;
  }));
  mail.clear();
  collectUntil(
      *probe, mail, [](const MOOSMSG_LIST&) { return false; }, 0.3);
  mail.clear();
  const int n = 30000;
  for (int i = 0; i < n; ++i) probe->Notify("IN_VAR", double(i));
  BOOST_REQUIRE(collectUntil(
      *probe, mail, [&](const MOOSMSG_LIST& m) { return countKey(m, "OUT_VAR") >= size_t(n); },
      30));
  int expect = 0;
  bool ordered = true;
  for (const CMOOSMsg& m : mail)
    if (m.GetKey() == "OUT_VAR") ordered = ordered && m.GetDouble() == 2 * expect++;
  BOOST_CHECK(ordered);
  BOOST_CHECK_EQUAL(countKey(mail, "OUT_VAR"), size_t(n));
  // Iterate kept its pace (20 Hz) through the flood: no gap of many periods.
  double worst = 0;
  for (const CMOOSMsg& m : mail)
    if (m.GetKey() == "UCLIENTTESTAPP_ITER_GAP") worst = std::max(worst, m.GetDouble());
  BOOST_CHECK_GT(countKey(mail, "UCLIENTTESTAPP_ITER_GAP"), 0u);
  BOOST_CHECK_LT(worst, 10.0);
}

BOOST_AUTO_TEST_CASE(iterate_mode_1_answers_mail_without_waiting_for_the_tick) {
  AppOnDB on_db("  IterateMode = 1\n  MaxAppTick = 0\n  AppTick = 0.2\n");
  auto& [db, mission, app, probe] = on_db;
  probe->Register("OUT_VAR", 0);
  BOOST_REQUIRE(app.waitForOutput("EVENT connect", 10, true));
  MOOSMSG_LIST mail;
  BOOST_REQUIRE(collectUntil(
      *probe, mail,
      [&](const MOOSMSG_LIST& m) {
        probe->Notify("IN_VAR", -1.0);
        return find(m, "OUT_VAR") != nullptr;
      },
      10));
  // AppTick 0.2 Hz would mean up to 5 s; mail-driven iteration answers at once.
  for (int i = 0; i < 3; ++i) {
    mail.clear();
    double sent = MOOSRealTime();
    probe->Notify("IN_VAR", double(i));
    BOOST_REQUIRE(collectUntil(
        *probe, mail,
        [&](const MOOSMSG_LIST& m) {
          for (const CMOOSMsg& out : m)
            if (out.GetKey() == "OUT_VAR" && out.GetDouble() == 2 * i) return true;
          return false;
        },
        5));
    BOOST_CHECK_LT(MOOSRealTime() - sent, 1.0);
  }
}

BOOST_AUTO_TEST_CASE(sigterm_ends_the_app_cleanly) {
  AppOnDB on_db;
  auto& [db, mission, app, probe] = on_db;
  probe->Register("BYE", 0);
  BOOST_REQUIRE(app.waitForOutput("EVENT connect", 10, true));
  MOOSMSG_LIST answers;
  probe->ServerRequest("VAR_SUMMARY", answers, 2);  // the registration is in
  auto start = std::chrono::steady_clock::now();
  int status = app.stop(SIGTERM, 3.0);
  BOOST_CHECK(WIFEXITED(status));
  BOOST_CHECK_EQUAL(WEXITSTATUS(status), 0);
  BOOST_CHECK_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
                 2.0);
  BOOST_CHECK(app.errorOutput().find("EVENT quit") != std::string::npos);
  MOOSMSG_LIST mail;
  BOOST_CHECK(collectUntil(*probe, mail, [](const MOOSMSG_LIST& m) { return find(m, "BYE"); }));
}

BOOST_AUTO_TEST_CASE(help_example_interface_version) {
  moos::test::TestProcess ex("uClientTestApp", {"--example"});
  BOOST_REQUIRE(ex.waitExit(10));
  BOOST_CHECK(ex.output().find("uClientTestApp Example MOOS Configuration") != std::string::npos);
  BOOST_CHECK(ex.output().find("in_var = IN_VAR") != std::string::npos);
  moos::test::TestProcess in("uClientTestApp", {"-i"});
  BOOST_REQUIRE(in.waitExit(10));
  BOOST_CHECK(in.output().find("OUT_STR") != std::string::npos);
  BOOST_CHECK(in.output().find("APPCAST_REQ") != std::string::npos);
  moos::test::TestProcess help("uClientTestApp", {"--help"});
  BOOST_REQUIRE(help.waitExit(10));
  BOOST_CHECK(help.output().find("term_report_interval") != std::string::npos);
  moos::test::TestProcess v("uClientTestApp", {"-v"});
  auto status = v.waitExit(10);
  BOOST_REQUIRE(status);
  BOOST_CHECK_EQUAL(*status, 0);
  BOOST_CHECK(v.output().find("moosivp") != std::string::npos);
}
