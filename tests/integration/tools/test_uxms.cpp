// uXMS against a real MOOSDB (users guide ch. 53): its report read from a pipe (reports
// follow one another on stdout when it is not a terminal) and from a pseudo-terminal with
// keys typed into it.
#include <sys/wait.h>

#include <boost/test/unit_test.hpp>
#include <cstdio>
#include <set>

#include "MOOSDBProcess.h"
#include "PtyProcess.h"
#include "TestProcess.h"
#include "WireTestClient.h"

using moos::test::MOOSDBProcess;
using moos::test::TestProcess;
using moos::test::WireTestClient;

namespace {

// Waits until the DB has applied everything `c` sent (a server request is answered in order).
void settle(WireTestClient& c) {
  c.serverRequest("VAR_SUMMARY");
  c.collect([](const CMOOSMsg& m) { return m.GetKey() == "VAR_SUMMARY"; }, 5);
}

std::vector<std::string> server(const MOOSDBProcess& db) {
  return {"--serverhost=127.0.0.1", "--serverport=" + std::to_string(db.port()), "--termint=0"};
}

std::vector<std::string> operator+(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The last report in the output. On a terminal each report starts by clearing the screen;
// in a pipe each opens with a bar of '=', its header line and another bar.
std::string lastReport(const std::string& out) {
  if (size_t clear = out.rfind("\033[2J"); clear != std::string::npos) return out.substr(clear);
  std::vector<size_t> bars;
  size_t line = 0;
  while (line < out.size()) {
    size_t end = out.find('\n', line);
    if (end == std::string::npos) end = out.size();
    if (end - line >= 20 && out.find_first_not_of('=', line) >= end) bars.push_back(line);
    line = end + 1;
  }
  return bars.size() < 2 ? out : out.substr(bars[bars.size() - 2]);
}

// Runs uXMS to write `reports` reports and exit; returns stdout.
std::string runUntilDone(const std::vector<std::string>& args, unsigned reports = 1) {
  TestProcess p("uXMS", args + std::vector<std::string>{"--reports=" + std::to_string(reports)});
  auto status = p.waitExit(15);
  BOOST_CHECK(status && WIFEXITED(*status) && WEXITSTATUS(*status) == 0);
  return p.output();
}

}  // namespace

BOOST_AUTO_TEST_CASE(shows_values_sources_and_virgins) {
  MOOSDBProcess db;
  WireTestClient w(db.port());
  w.handshake("pHelmIvP");
  w.notify("DEPLOY", std::string("false"));
  w.notify("NAV_X", -10.0);
  settle(w);
  const std::string r = lastReport(
      runUntilDone(server(db) + std::vector<std::string>{"DEPLOY", "NAV_X", "RETURN", "-s"}));
  BOOST_TEST_MESSAGE(r);
  BOOST_CHECK(contains(r, "VarName  (S)ource  (T)  (C)  VarValue (SCOPING:EVENTS)"));
  BOOST_CHECK(contains(r, "DEPLOY   pHelmIvP            \"false\""));
  BOOST_CHECK(contains(r, "NAV_X    pHelmIvP            -10"));
  BOOST_CHECK(contains(r, "RETURN                       n/a"));
  BOOST_CHECK(contains(r, "uXMS_"));  // registered under a random suffix
}

BOOST_AUTO_TEST_CASE(shows_what_upokedb_pokes_with_time_since_db_start) {
  MOOSDBProcess db;
  TestProcess xms("uXMS",
                  server(db) + std::vector<std::string>{"FOO", "TEMP", "--show=source,time"});
  BOOST_REQUIRE(xms.waitForOutput("n/a", 10));
  TestProcess poke("uPokeDB", {"FOO=bar", "TEMP:=98.6", "--host=127.0.0.1",
                               "--port=" + std::to_string(db.port())});
  BOOST_REQUIRE(poke.waitExit(15));
  BOOST_REQUIRE(xms.waitForOutput("\"98.6\"", 10));
  BOOST_REQUIRE(xms.waitForOutput("\"bar\"", 10));
  const std::string r = lastReport(xms.output());
  BOOST_TEST_MESSAGE(r);
  BOOST_CHECK(contains(r, "FOO      uPokeDB"));
  // Seconds since the DB started: small, not a Unix time.
  size_t at = r.find("FOO      uPokeDB   ");
  BOOST_REQUIRE(at != std::string::npos);
  const double t = std::atof(r.c_str() + at + 19);
  BOOST_CHECK_GE(t, 0.0);
  BOOST_CHECK_LT(t, 60.0);
}

BOOST_AUTO_TEST_CASE(history_mode_folds_repeated_values) {
  MOOSDBProcess db;
  TestProcess xms("uXMS", server(db) + std::vector<std::string>{"--history=DESIRED_HEADING", "-s"});
  BOOST_REQUIRE(xms.waitForOutput("(S)ource", 10));
  // The history starts when uXMS first hears the variable, so post after it subscribed.
  BOOST_REQUIRE(xms.waitForOutput("DESIRED_HEADING", 10));
  WireTestClient w(db.port());
  w.handshake("pHelmIvP");
  w.notify("DESIRED_HEADING", 113.0);
  for (int i = 0; i < 3; ++i) w.notify("DESIRED_HEADING", 114.0);
  w.notify("DESIRED_HEADING", 157.0);
  settle(w);
  // The scoping report lists the history variable; the history mode is its own content mode,
  // chosen from the mission file here.
  BOOST_REQUIRE(xms.waitForOutput("157", 10));
  const std::string mission = moos::test::writeTempFile(
      "ServerHost = 127.0.0.1\nServerPort = " + std::to_string(db.port()) +
          "\nProcessConfig = uXMS\n{\n  content_mode = history\n  history_var = DESIRED_HEADING\n"
          "  display_source = true\n  term_report_interval = 0\n}\n",
      ".moos");
  TestProcess hist("uXMS", {mission});
  BOOST_REQUIRE(hist.waitForOutput("(HISTORY:EVENTS)", 10));
  w.notify("DESIRED_HEADING", 160.0);
  w.notify("DESIRED_HEADING", 160.0);
  w.notify("DESIRED_HEADING", 161.0);
  settle(w);
  BOOST_REQUIRE(hist.waitForOutput("(1) 161", 10));
  std::remove(mission.c_str());
  const std::string r = lastReport(hist.output());
  BOOST_TEST_MESSAGE(r);
  BOOST_CHECK(
      contains(r, "DESIRED_HEADING  pHelmIvP            (1) 157"));  // the value it joined with
  BOOST_CHECK(contains(r, "(2) 160"));
  BOOST_CHECK(r.find("(2) 160") < r.find("(1) 161"));
}

BOOST_AUTO_TEST_CASE(all_variables) {
  MOOSDBProcess db;
  WireTestClient w(db.port());
  w.handshake("pWriter");
  w.notify("ALPHA_ONE", 1.0);
  w.notify("BRAVO_TWO", std::string("two"));
  settle(w);
  const std::string r = lastReport(runUntilDone(server(db) + std::vector<std::string>{"--all"}));
  BOOST_TEST_MESSAGE(r);
  BOOST_CHECK(contains(r, "ALPHA_ONE"));
  BOOST_CHECK(contains(r, "\"two\""));
  BOOST_CHECK(contains(r, "DB_UPTIME"));
  BOOST_CHECK(r.find("ALPHA_ONE") < r.find("BRAVO_TWO"));  // name order
  // With a filter only matching names remain.
  const std::string f =
      lastReport(runUntilDone(server(db) + std::vector<std::string>{"--all", "--filter=BRAVO"}));
  BOOST_CHECK(contains(f, "BRAVO_TWO"));
  BOOST_CHECK(!contains(f, "ALPHA_ONE"));
}

BOOST_AUTO_TEST_CASE(source_scopes_every_variable_of_an_app) {
  MOOSDBProcess db;
  WireTestClient a(db.port()), b(db.port());
  a.handshake("pGPS");
  b.handshake("pOther");
  a.notify("GPS_X", 19.3);
  b.notify("OTHER_X", 5.0);
  settle(a);
  settle(b);
  TestProcess xms("uXMS", server(db) + std::vector<std::string>{"--src=pGPS", "-s"});
  BOOST_REQUIRE(xms.waitForOutput("GPS_X", 10));
  a.notify("GPS_Y", 923.1);
  settle(a);
  BOOST_REQUIRE(xms.waitForOutput("923.1", 10));
  // Not a filter: another writer of a scoped variable shows too.
  b.notify("GPS_X", 20.0);
  settle(b);
  BOOST_REQUIRE(xms.waitForOutput("pOther", 10));
  const std::string r = lastReport(xms.output());
  BOOST_TEST_MESSAGE(r);
  BOOST_CHECK(contains(r, "GPS_X    pOther"));
  BOOST_CHECK(contains(r, "GPS_Y    pGPS"));
  BOOST_CHECK(!contains(r, "OTHER_X"));
}

BOOST_AUTO_TEST_CASE(truncation_and_colormap) {
  MOOSDBProcess db;
  WireTestClient w(db.port());
  w.handshake("pHelmIvP");
  w.notify("LONG", std::string(100, 'z'));
  settle(w);
  const std::string r = lastReport(runUntilDone(
      server(db) + std::vector<std::string>{"LONG", "--trunc=20", "--colormap=pHelmIvP,red"}));
  BOOST_CHECK(contains(r, "\033[31mLONG"));
  BOOST_CHECK(contains(r, "\"" + std::string(20, 'z') + "...\"\033[0m"));
}

BOOST_AUTO_TEST_CASE(mission_file_block_and_clean) {
  MOOSDBProcess db;
  WireTestClient w(db.port());
  w.handshake("pApp");
  w.notify("FILE_VAR", 1.0);
  w.notify("CL_VAR", 2.0);
  settle(w);
  const std::string mission = moos::test::writeTempFile(
      "ServerHost = 127.0.0.1\nServerPort = " + std::to_string(db.port()) +
          "\nProcessConfig = uXMS\n{\n  var = FILE_VAR\n  term_report_interval = 0\n}\n",
      ".moos");
  const std::string both = lastReport(runUntilDone({mission, "CL_VAR"}));
  const std::string clean = lastReport(runUntilDone({mission, "CL_VAR", "--clean"}));
  std::remove(mission.c_str());
  BOOST_CHECK(contains(both, "FILE_VAR") && contains(both, "CL_VAR"));
  BOOST_CHECK(!contains(clean, "FILE_VAR") && contains(clean, "CL_VAR"));
}

BOOST_AUTO_TEST_CASE(bad_options_exit_with_an_error) {
  TestProcess p("uXMS", {"--mode=fast", "--serverport=9000", "--serverhost=localhost"});
  auto status = p.waitExit(10);
  BOOST_REQUIRE(status);
  BOOST_CHECK(WIFEXITED(*status) && WEXITSTATUS(*status) == 1);
  BOOST_CHECK(contains(p.errorOutput(), "--mode"));
}

BOOST_AUTO_TEST_CASE(keys_through_a_terminal) {
  MOOSDBProcess db;
  WireTestClient w(db.port());
  w.handshake("pHelmIvP");
  w.notify("DEPLOY", std::string("true"));
  settle(w);
  PtyProcess xms("uXMS", server(db) + std::vector<std::string>{"DEPLOY"});
  BOOST_REQUIRE(xms.waitForOutput("(SCOPING:EVENTS)", 10));
  BOOST_CHECK(xms.waitForOutput("\033[2J", 1));  // each report replaces the screen
  xms.mark();
  xms.type("s");
  BOOST_CHECK(xms.waitForOutput("(S)ource", 5));
  BOOST_CHECK(xms.waitForOutput("pHelmIvP", 5));
  xms.mark();
  xms.type("h");
  BOOST_CHECK(xms.waitForOutput("Refresh Mode: Update then Pause", 5));
  xms.mark();
  xms.type("h");
  BOOST_CHECK(xms.waitForOutput("(SCOPING:EVENTS)", 5));
  xms.mark();
  xms.type(" ");
  BOOST_CHECK(xms.waitForOutput("(SCOPING:PAUSED)", 5));
  // Paused: new mail does not redraw, space does.
  xms.mark();
  w.notify("DEPLOY", std::string("later"));
  settle(w);
  BOOST_CHECK(!xms.waitForOutput("later", 1.5));
  xms.type(" ");
  BOOST_CHECK(xms.waitForOutput("\"later\"", 5));
  xms.mark();
  xms.type("p");
  BOOST_CHECK(xms.waitForOutput("Process Name", 5));
  BOOST_CHECK(xms.waitForOutput("pHelmIvP", 5));
  xms.mark();
  xms.type("+");
  BOOST_CHECK(xms.waitForOutput("Include a process > []", 5));
  xms.type("\033");
  xms.mark();
  xms.type("e");
  BOOST_CHECK(xms.waitForOutput("(SCOPING:EVENTS)", 5));
  // 'A' shows every variable, 'a' goes back; the scoped variable keeps updating after the
  // wildcard subscription is undone.
  w.notify("UNSCOPED", 7.0);
  settle(w);
  xms.mark();
  xms.type("A");
  BOOST_CHECK(xms.waitForOutput("UNSCOPED", 5));
  xms.type("a");
  xms.mark();
  w.notify("DEPLOY", std::string("after_revert"));
  settle(w);
  BOOST_CHECK(xms.waitForOutput("\"after_revert\"", 5));
  xms.drain(0.5);  // the rest of that report
  BOOST_CHECK(!contains(lastReport(xms.output()), "UNSCOPED"));
  xms.type("\003");  // Ctrl-C ends it
  auto status = xms.waitExit(5);
  BOOST_REQUIRE(status);
  BOOST_CHECK(WIFSIGNALED(*status) || WIFEXITED(*status));
}

BOOST_AUTO_TEST_CASE(prompts_for_server_on_a_terminal) {
  MOOSDBProcess db;
  PtyProcess xms("uXMS", {"X", "--termint=0"});
  BOOST_REQUIRE(xms.waitForOutput("Enter Server: [localhost]", 10));
  xms.type("127.0.0.1\n");
  BOOST_REQUIRE(xms.waitForOutput("The server is set to \"127.0.0.1\"", 5));
  BOOST_REQUIRE(xms.waitForOutput("Enter Port: [9000]", 5));
  xms.type(std::to_string(db.port()) + "\n");
  BOOST_REQUIRE(xms.waitForOutput("The port is set to \"" + std::to_string(db.port()) + "\"", 5));
  BOOST_CHECK(xms.waitForOutput("(SCOPING:EVENTS)", 10));
}

BOOST_AUTO_TEST_CASE(publishes_its_report_as_an_appcast_without_colors) {
  MOOSDBProcess db;
  WireTestClient viewer(db.port());
  viewer.handshake("uMAC");
  viewer.registerVar("APPCAST");
  viewer.notify("DEPLOY", std::string("true"));
  settle(viewer);
  TestProcess xms("uXMS", server(db) + std::vector<std::string>{"DEPLOY", "--colormap=DEPLOY,red"});
  BOOST_REQUIRE(xms.waitForOutput("\033[31mDEPLOY", 10));  // the terminal gets colors
  viewer.notify("APPCAST_REQ", std::string("node=any,app=any,duration=5,key=test,thresh=any"));
  auto mail = viewer.collect(
      [](const CMOOSMsg& m) {
        return m.GetKey() == "APPCAST" && m.GetString().find("\"true\"") != std::string::npos;
      },
      10);
  BOOST_REQUIRE(!mail.empty());
  const std::string cast = mail.back().GetString();
  BOOST_TEST_MESSAGE(cast);
  BOOST_CHECK(contains(cast, "proc=uXMS_"));
  BOOST_CHECK(contains(cast, "(SCOPING:EVENTS)"));
  BOOST_CHECK(!contains(cast, "\033"));
}

BOOST_AUTO_TEST_CASE(paused_shows_a_first_report_and_streaming_keeps_reporting) {
  MOOSDBProcess db;
  const std::string paused = runUntilDone(server(db) + std::vector<std::string>{"X", "-p"});
  BOOST_CHECK(contains(paused, "(SCOPING:PAUSED)"));
  // Streaming: a report every iteration without any mail, the iteration counter rising.
  const std::string streaming =
      runUntilDone(server(db) + std::vector<std::string>{"X", "--mode=streaming"}, 3);
  size_t count = 0;
  for (size_t at = streaming.find("(SCOPING:STREAMING)"); at != std::string::npos;
       at = streaming.find("(SCOPING:STREAMING)", at + 1))
    ++count;
  BOOST_CHECK_EQUAL(count, 3u);
  std::set<std::string> headers;  // "uXMS_N #1   0/0(<iteration>)", one per report
  for (size_t at = streaming.find("uXMS_"); at != std::string::npos;
       at = streaming.find("uXMS_", at + 1))
    headers.insert(streaming.substr(at, streaming.find('\n', at) - at));
  BOOST_CHECK_EQUAL(headers.size(), 3u);
}

BOOST_AUTO_TEST_CASE(include_and_exclude_a_process_through_the_terminal) {
  MOOSDBProcess db;
  WireTestClient gps(db.port()), helm(db.port());
  gps.handshake("pGPS");
  helm.handshake("pHelmIvP");
  gps.notify("GPS_X", 19.5);
  helm.notify("DEPLOY", std::string("true"));
  settle(gps);
  settle(helm);
  PtyProcess xms("uXMS", server(db) + std::vector<std::string>{"DEPLOY"});
  BOOST_REQUIRE(xms.waitForOutput("\"true\"", 10));
  // DB_CLIENTS comes every 2 s; the processes table fills from it.
  xms.type("p");
  BOOST_REQUIRE(xms.waitForOutput("pGPS", 10));
  xms.drain(0.3);
  const std::string table = lastReport(xms.output());
  const size_t row = table.rfind('\n', table.find("pGPS")) + 1;
  const char id = table[row];
  BOOST_TEST_MESSAGE("pGPS has ID " << id);
  xms.type("+");
  BOOST_REQUIRE(xms.waitForOutput("Include a process > []", 5));
  xms.mark();
  xms.type(std::string(1, id) + "\r");
  BOOST_CHECK(xms.waitForOutput("GPS_X", 5));  // back in scoping, with pGPS's variables
  BOOST_CHECK(xms.waitForOutput("19.5", 5));
  xms.type("-");
  BOOST_REQUIRE(xms.waitForOutput("Exclude a process > []", 5));
  xms.drain(0.3);
  BOOST_CHECK(contains(lastReport(xms.output()), "+" + std::string(1, id)));  // marked included
  xms.mark();
  xms.type(std::string(1, id) + "\r");  // now excluded: what it wrote last is hidden
  xms.drain(1.0);
  const std::string r = lastReport(xms.output());
  BOOST_CHECK(contains(r, "DEPLOY"));
  BOOST_CHECK(!contains(r, "GPS_X"));
}

BOOST_AUTO_TEST_CASE(run_alias_as_pantler_passes_it_names_block_and_client) {
  MOOSDBProcess db;
  WireTestClient gps(db.port());
  gps.handshake("iGPS");
  gps.notify("GPS_SPEED", 0.0);
  gps.notify("GPS_X", std::string("19.3,"));
  settle(gps);
  const std::string mission = moos::test::writeTempFile(
      "ServerHost = 127.0.0.1\nServerPort = " + std::to_string(db.port()) +
          "\nProcessConfig = uXMS_GPS\n{\n  SOURCE = iGPS\n  trunc_data = true\n}\n",
      ".moos");
  const std::string r = lastReport(runUntilDone({mission, "uXMS_GPS"}));
  std::remove(mission.c_str());
  BOOST_TEST_MESSAGE(r);
  BOOST_CHECK(contains(r, "uXMS_GPS #1"));  // the alias, without a random suffix
  BOOST_CHECK(contains(r, "0/0("));         // no configuration warnings
  BOOST_CHECK(contains(r, "GPS_SPEED"));
  BOOST_CHECK(contains(r, "\"19.3,\""));
}
