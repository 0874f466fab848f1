// uPokeDB against a real MOOSDB (users guide ch. 56): every documented form of a poke, the
// server given by a mission file or by --host/--port, and the before/after report.
#include <sys/wait.h>

#include <boost/test/unit_test.hpp>
#include <cstdio>

#include "MOOSDBProcess.h"
#include "MOOSTime.h"
#include "TestProcess.h"
#include "WireTestClient.h"

using moos::test::MOOSDBProcess;
using moos::test::TestProcess;
using moos::test::WireTestClient;

namespace {

struct PokeResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

PokeResult poke(const MOOSDBProcess& db, std::vector<std::string> args) {
  args.push_back("--host=127.0.0.1");
  args.push_back("--port=" + std::to_string(db.port()));
  TestProcess p("uPokeDB", args);
  auto status = p.waitExit(15);
  PokeResult r;
  if (status && WIFEXITED(*status)) r.exit_code = WEXITSTATUS(*status);
  r.out = p.output();
  r.err = p.errorOutput();
  return r;
}

// The DB's current message for `var`, read by a wire-level subscriber.
CMOOSMsg current(const MOOSDBProcess& db, const std::string& var) {
  WireTestClient c(db.port());
  c.handshake("reader_" + var);
  c.registerVar(var);
  auto mail = c.collect([&](const CMOOSMsg& m) { return m.GetKey() == var; }, 5);
  for (const CMOOSMsg& m : mail)
    if (m.GetKey() == var) return m;
  return {};
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::string section(const std::string& out, const std::string& heading) {
  size_t at = out.find(heading);
  if (at == std::string::npos) return "";
  size_t end = out.find("\n\n", at);
  return out.substr(at, end == std::string::npos ? std::string::npos : end - at);
}

}  // namespace

BOOST_AUTO_TEST_CASE(posts_doubles_strings_and_forced_strings) {
  MOOSDBProcess db;
  PokeResult r = poke(db, {"FOO=bar", "TEMP=98.6", "MOTTO=such is life", "TEMP_STRING:=98.6"});
  BOOST_CHECK_EQUAL(r.exit_code, 0);
  CMOOSMsg temp = current(db, "TEMP");
  BOOST_CHECK(temp.IsDouble());
  BOOST_CHECK_CLOSE(temp.GetDouble(), 98.6, 1e-9);
  BOOST_CHECK_EQUAL(temp.GetSource(), "uPokeDB");
  CMOOSMsg forced = current(db, "TEMP_STRING");
  BOOST_CHECK(forced.IsString());
  BOOST_CHECK_EQUAL(forced.GetString(), "98.6");
  BOOST_CHECK_EQUAL(current(db, "FOO").GetString(), "bar");
  BOOST_CHECK_EQUAL(current(db, "MOTTO").GetString(), "such is life");
}

BOOST_AUTO_TEST_CASE(before_and_after_report) {
  MOOSDBProcess db;
  {
    WireTestClient writer(db.port());
    writer.handshake("uTimerScript");
    writer.notify("DEPLOY", std::string("false"));
    writer.serverRequest("VAR_SUMMARY");  // round trip: the write is applied
    writer.collect([](const CMOOSMsg& m) { return m.GetKey() == "VAR_SUMMARY"; }, 5);
  }
  PokeResult r = poke(db, {"DEPLOY=true,", "RETURN=true"});
  BOOST_CHECK_EQUAL(r.exit_code, 0);
  const std::string prior = section(r.out, "PRIOR to Poking the MOOSDB");
  const std::string after = section(r.out, "AFTER Poking the MOOSDB");
  BOOST_TEST_MESSAGE(r.out);
  BOOST_REQUIRE(!prior.empty());
  BOOST_REQUIRE(!after.empty());
  BOOST_CHECK(contains(prior, "VarName  (S)ource      (T)ime  VarValue"));
  BOOST_CHECK(contains(prior, "DEPLOY   uTimerScript"));
  BOOST_CHECK(contains(prior, "\"false\""));
  BOOST_CHECK(contains(prior, "RETURN   n/a           n/a     n/a"));
  BOOST_CHECK(contains(after, "DEPLOY   uPokeDB"));
  BOOST_CHECK(contains(after, "\"true\""));
  BOOST_CHECK(!contains(after, "n/a"));
  BOOST_CHECK(r.out.find("PRIOR") < r.out.find("AFTER"));
}

BOOST_AUTO_TEST_CASE(type_mismatch_has_no_effect_and_shows_so) {
  MOOSDBProcess db;
  BOOST_CHECK_EQUAL(poke(db, {"SPEED=2.5"}).exit_code, 0);
  PokeResult r = poke(db, {"SPEED=fast"});
  BOOST_CHECK_EQUAL(r.exit_code, 0);
  BOOST_CHECK(contains(section(r.out, "AFTER Poking the MOOSDB"), "2.5"));
  BOOST_CHECK(current(db, "SPEED").IsDouble());
}

BOOST_AUTO_TEST_CASE(moostime_macro) {
  MOOSDBProcess db;
  const double before = MOOSTime();
  PokeResult r =
      poke(db, {"FOOBAR=color:red,temp=blue,timestamp=@MOOSTIME", "TIME_OF_START=@MOOSTIME"});
  const double after = MOOSTime();
  BOOST_CHECK_EQUAL(r.exit_code, 0);
  CMOOSMsg start = current(db, "TIME_OF_START");
  BOOST_REQUIRE(start.IsDouble());
  BOOST_CHECK_GE(start.GetDouble(), before - 1);
  BOOST_CHECK_LE(start.GetDouble(), after + 1);
  CMOOSMsg text = current(db, "FOOBAR");
  BOOST_REQUIRE(text.IsString());
  const std::string prefix = "color:red,temp=blue,timestamp=";
  BOOST_REQUIRE(text.GetString().rfind(prefix, 0) == 0);
  const double stamp = std::atof(text.GetString().substr(prefix.size()).c_str());
  BOOST_CHECK_GE(stamp, before - 1);
  BOOST_CHECK_LE(stamp, after + 1);
}

BOOST_AUTO_TEST_CASE(server_from_the_mission_file) {
  MOOSDBProcess db;
  const std::string mission = moos::test::writeTempFile(
      "ServerHost = 127.0.0.1\nServerPort = " + std::to_string(db.port()) + "\n", ".moos");
  TestProcess p("uPokeDB", {mission, "FROM_FILE=1"});
  auto status = p.waitExit(15);
  std::remove(mission.c_str());
  BOOST_REQUIRE(status);
  BOOST_CHECK(WIFEXITED(*status) && WEXITSTATUS(*status) == 0);
  BOOST_CHECK_EQUAL(current(db, "FROM_FILE").GetDouble(), 1.0);
}

BOOST_AUTO_TEST_CASE(bad_arguments_exit_with_an_error) {
  MOOSDBProcess db;
  BOOST_CHECK_EQUAL(poke(db, {}).exit_code, 1);      // nothing to poke
  BOOST_CHECK_EQUAL(poke(db, {"=5"}).exit_code, 1);  // no name
  BOOST_CHECK_EQUAL(poke(db, {"X=1", "--port=x"}).exit_code, 1);
}

BOOST_AUTO_TEST_CASE(help_and_interface) {
  TestProcess help("uPokeDB", {"--help"});
  BOOST_REQUIRE(help.waitExit(10));
  BOOST_CHECK(contains(help.output(), "Usage: uPokeDB"));
  BOOST_CHECK(contains(help.output(), "--host="));
  TestProcess iface("uPokeDB", {"-i"});
  BOOST_REQUIRE(iface.waitExit(10));
  BOOST_CHECK(contains(iface.output(), "USER-DEFINED"));
}
