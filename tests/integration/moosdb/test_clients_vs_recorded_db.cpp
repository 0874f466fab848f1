// Compatibility the other way round from test_moosdb_vectors: OUR client library and apps
// against the ORIGINAL MOOSDB, as recorded in ../shared/spec/moos-wire-vectors. A
// RecordedMOOSDB plays the DB side of one capture to the program under test (recorded
// welcome, TIMING echoes shaped like the recorded ones, the recorded pushes and request
// answers byte for byte), and the test checks the program does what a user would see with
// the real DB, and that what it sends has the shape of what the real client sent.
#include <sys/wait.h>

#include <boost/test/unit_test.hpp>
#include <cstdio>
#include <sstream>

#include "MOOSDBProcess.h"
#include "RecordedMOOSDB.h"
#include "TestProcess.h"
#include "WireCodec.h"

using moos::test::RecordedMOOSDB;
using moos::test::TestProcess;

namespace {

// Every field but the time stamp and the id (both depend on the run), with the client's
// name written as <name> so ours and the recorded client compare.
std::string shape(const CMOOSMsg& m, const std::string& name) {
  auto named = [&](const std::string& s) { return s == name ? std::string("<name>") : s; };
  std::ostringstream s;
  s << m.GetMsgType() << m.GetType() << " src=" << named(m.GetSource())
    << " aux=" << m.GetSourceAux() << " community=" << m.GetCommunity()
    << " key=" << named(m.GetKey()) << " dval=" << m.GetDouble() << " dval2=" << m.GetDoubleAux()
    << " sval=" << named(m.GetString());
  return s.str();
}

const CMOOSMsg* findMsg(const std::vector<CMOOSMsg>& msgs, char type, const std::string& key) {
  for (const CMOOSMsg& m : msgs)
    if (m.GetMsgType() == type && m.GetKey() == key) return &m;
  return nullptr;
}

// The recorded client's message of `type` and `key`; the test fails if the recording has none.
CMOOSMsg recorded(const RecordedMOOSDB& db, char type, const std::string& key) {
  const CMOOSMsg* m = findMsg(db.recordedClientMessages(), type, key);
  BOOST_REQUIRE_MESSAGE(m, "the recording has no " << type << " " << key);
  return *m;
}

// Our client's name: the sval of its handshake.
std::string clientName(const RecordedMOOSDB& db) {
  const auto packets = db.packets();
  BOOST_REQUIRE(!packets.empty() && !packets.front().empty());
  return packets.front().front().GetString();
}

// Our client's banner, handshake and `keys` REGISTERs against the recorded client's.
void checkConnectsLikeTheRecordedClient(const RecordedMOOSDB& db,
                                        const std::vector<std::string>& keys) {
  std::string problems;
  for (const std::string& p : db.problems()) problems += "\n  " + p;
  BOOST_TEST(problems.empty(), "RecordedMOOSDB saw:" << problems);
  BOOST_TEST(db.bannerMatched());
  BOOST_TEST(db.receivedBanner() == moos::wire::banner());
  const auto packets = db.packets();
  BOOST_REQUIRE_GE(packets.size(), 2u);
  const std::string ours = clientName(db);
  const std::string theirs = db.recordedClientName();
  BOOST_TEST(packets[0].size() == 1u);  // the handshake packet holds the handshake only
  BOOST_TEST(shape(packets[0][0], ours) == shape(recorded(db, MOOS_DATA, "asynchronous"), theirs));
  const std::vector<CMOOSMsg> all = db.messages();
  for (const std::string& key : keys) {
    const CMOOSMsg* reg = findMsg(all, MOOS_REGISTER, key);
    BOOST_REQUIRE_MESSAGE(reg, "no REGISTER of " << key);
    BOOST_TEST(reg->GetSource() == ours);
    BOOST_TEST(shape(*reg, ours) == shape(recorded(db, MOOS_REGISTER, key), theirs));
  }
  // As the recorded client, a TIMING leads the first packet after the handshake.
  BOOST_REQUIRE(!packets[1].empty());
  BOOST_TEST(shape(packets[1][0], ours) ==
             shape(recorded(db, MOOS_TIMING, "_async_timing"), theirs));
}

bool exitedWith(std::optional<int> status, int code) {
  return status && WIFEXITED(*status) && WEXITSTATUS(*status) == code;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The words of the first report/table line whose first word is `name`.
std::string row(const std::string& text, const std::string& name) {
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string first, word, joined;
    if (!(words >> first) || first != name) continue;
    joined = first;
    while (words >> word) joined += " " + word;
    return joined;
  }
  return "";
}

std::vector<std::string> serverArgs(const RecordedMOOSDB& db) {
  return {"--serverhost=127.0.0.1", "--serverport=" + std::to_string(db.port())};
}

}  // namespace

// Vector 01: the original DB pushed X (double, 0 then 1) and BIN (6-byte binary) from "pub"
// to umm subscribed to X and BIN. Our uXMS subscribed to the same must show them. The
// recording holds no answer to uXMS's VAR_SUMMARY request, so its first report comes after
// that request's 2 s time-out.
BOOST_AUTO_TEST_CASE(uxms_shows_what_the_original_db_pushed) {
  RecordedMOOSDB db("01-async-umm-subscriber.hex");
  std::vector<std::string> args = serverArgs(db);
  args.insert(args.end(), {"--termint=0", "X", "BIN", "-s", "--reports=1"});
  TestProcess xms("uXMS", args);
  const auto status = xms.waitExit(20);
  const std::string out = xms.output();
  BOOST_TEST_MESSAGE(out);
  BOOST_TEST(exitedWith(status, 0), "uXMS did not exit 0:\n" << out << xms.errorOutput());
  BOOST_TEST(db.pushesSent());
  BOOST_TEST(row(out, "X") == "X pub 1");
  BOOST_TEST(row(out, "BIN") == "BIN pub <binary 6 bytes>");

  checkConnectsLikeTheRecordedClient(db, {"X", "BIN"});
  BOOST_TEST(contains(clientName(db), "uXMS_"));
  BOOST_TEST(db.timingEchoes() >= 1);
}

// Vector 13 is the only capture in which the original DB answers an asynchronous client's
// ALL request, which uPokeDB needs before it pokes (and again after). The poke must reach
// the DB as a NOTIFY of the right key, type and value; uPokeDB's tables come from the
// recorded answer, so both show what the original DB held then (the recording cannot show
// the poke applied).
BOOST_AUTO_TEST_CASE(upokedb_pokes_the_original_db) {
  RecordedMOOSDB db("13-spec-client-all-request.hex");
  std::vector<std::string> args = {"RAW_D=7.25", "RAW_S:=poked"};
  args.push_back("--host=127.0.0.1");
  args.push_back("--port=" + std::to_string(db.port()));
  TestProcess poke("uPokeDB", args);
  const auto status = poke.waitExit(20);
  const std::string out = poke.output();
  BOOST_TEST_MESSAGE(out);
  BOOST_TEST(exitedWith(status, 0), "uPokeDB did not exit 0:\n" << out << poke.errorOutput());

  checkConnectsLikeTheRecordedClient(db, {"RAW_D", "RAW_S"});
  const std::string name = clientName(db);
  BOOST_TEST(contains(name, "uPokeDB"));
  const std::vector<CMOOSMsg> all = db.messages();
  const CMOOSMsg* d = findMsg(all, MOOS_NOTIFY, "RAW_D");
  const CMOOSMsg* s = findMsg(all, MOOS_NOTIFY, "RAW_S");
  BOOST_REQUIRE(d);
  BOOST_REQUIRE(s);
  BOOST_TEST(shape(*d, name) == "ND src=<name> aux= community= key=RAW_D dval=7.25 dval2=-1 sval=");
  BOOST_TEST(shape(*s, name) ==
             "NS src=<name> aux= community= key=RAW_S dval=-1 dval2=-1 sval=poked");
  // Request, pokes, request: in this order, so a real DB would answer the second after the pokes.
  std::string order;
  for (const CMOOSMsg& m : all)
    if (m.GetMsgType() == MOOS_SERVER_REQUEST || m.GetMsgType() == MOOS_NOTIFY)
      order += m.GetMsgType() == MOOS_NOTIFY ? m.GetKey() + " " : "Q:" + m.GetKey() + " ";
  BOOST_TEST(order == "Q:ALL RAW_D RAW_S Q:ALL ");
  // The PRIOR table read from the original's ALL answer: its source, time since the DB
  // started and value.
  BOOST_TEST(contains(out, "PRIOR to Poking the MOOSDB"), out);
  BOOST_TEST(row(out, "RAW_D") == "RAW_D rawpy 4.89 42.25");
  BOOST_TEST(row(out, "RAW_S") == "RAW_S rawpy 4.89 \"text value\"");
}

// Vector 07: the real asynchronous client library registered S_VAR, D_VAR, B_VAR and was
// sent "hello, moos" (S, source_aux aux-s) and 3.5 (D, aux-d). uClientTestApp, an app of
// our framework, subscribed to those names, must get the original's pushes as mail and
// answer them (OUT_VAR = 2 x D_VAR, OUT_STR = echo:S_VAR).
BOOST_AUTO_TEST_CASE(client_library_app_answers_the_original_dbs_pushes) {
  RecordedMOOSDB db("07-async-client-requests.hex");
  const std::string mission = moos::test::writeTempFile(
      "ServerHost = 127.0.0.1\nServerPort = " + std::to_string(db.port()) +
          "\nProcessConfig = uClientTestApp\n{\n  AppTick = 20\n  in_var = D_VAR\n"
          "  in_str = S_VAR\n}\n",
      ".moos");
  {
    TestProcess app("uClientTestApp", {mission});
    auto notifyOf = [](const std::string& key) {
      return
          [key](const CMOOSMsg& m) { return m.GetMsgType() == MOOS_NOTIFY && m.GetKey() == key; };
    };
    auto out_var = db.waitForMessage(notifyOf("OUT_VAR"), 10);
    auto out_str = db.waitForMessage(notifyOf("OUT_STR"), 10);
    BOOST_TEST_MESSAGE(app.errorOutput());
    BOOST_REQUIRE_MESSAGE(out_var && out_str, "no answer from the app:\n" << app.errorOutput());
    BOOST_TEST(out_var->IsDouble());
    BOOST_TEST(out_var->GetDouble() == 7.0);
    BOOST_TEST(out_str->IsString());
    BOOST_TEST(out_str->GetString() == "echo:hello, moos");
    BOOST_TEST(out_str->GetSource() == clientName(db));
    BOOST_TEST(app.waitForOutput("EVENT mail D_VAR", 5, true));
    checkConnectsLikeTheRecordedClient(db, {"D_VAR", "S_VAR"});
  }
  std::remove(mission.c_str());
}
