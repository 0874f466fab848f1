// Compatibility with the original MOOSDB: the client side of captured connections
// (../shared/spec/moos-wire-vectors) is replayed byte for byte against our DB, and every
// reply must carry the same messages as the original's (types, names, sources, values,
// ids), packet for packet. Time stamps differ by nature; the DB_* variables describe a
// different DB; the one documented deviation (docs/moosdb.md: wildcard unregister removes
// the filter) is named where it applies.
#include <boost/test/unit_test.hpp>
#include <sstream>

#include "MOOSDBProcess.h"
#include "RecordedMOOSDB.h"
#include "WireCodec.h"
#include "WireTestClient.h"

using moos::test::loadWireVector;
using moos::test::MOOSDBProcess;
using moos::test::WireTestClient;
using moos::test::WireVectorChunk;

namespace {

bool describesTheDB(const CMOOSMsg& m) { return m.GetKey().rfind("DB_", 0) == 0; }

std::string describe(const CMOOSMsg& m) {
  std::ostringstream s;
  s << m.GetMsgType() << m.GetType() << " key=" << m.GetKey() << " src=" << m.GetSource()
    << " id=" << m.GetMsgID();
  if (m.GetMsgType() == MOOS_NOTIFY) {
    s << " aux=" << m.GetSourceAux() << " community=" << m.GetCommunity();
    if (m.IsDouble())
      s << " dval=" << m.GetDouble();
    else if (m.GetKey() != "VAR_SUMMARY")  // lists every variable, the DB_* ones included
      s << " sval=" << m.GetString();
  }
  if (m.GetMsgType() == MOOS_WELCOME || m.GetMsgType() == MOOS_POISON)
    s << " sval=" << m.GetString() << " community=" << m.GetCommunity();
  return s.str();
}

std::vector<std::string> comparable(const std::vector<CMOOSMsg>& msgs) {
  std::vector<std::string> out;
  for (const CMOOSMsg& m : msgs)
    if (!describesTheDB(m)) out.push_back(describe(m));
  return out;
}

// Replays `file`; `adjust(chunk, expected)` may edit the expectation for a server chunk.
void replay(const std::string& file,
            const std::function<void(int, std::vector<std::string>&)>& adjust = {}) {
  MOOSDBProcess db({"--moos_community=wiretest"});
  WireTestClient c(db.port());
  for (const WireVectorChunk& chunk : loadWireVector(file)) {
    if (chunk.from_client) {
      c.sendRaw(chunk.bytes);
      continue;
    }
    std::vector<CMOOSMsg> original;
    std::string why;
    BOOST_REQUIRE(moos::wire::decodePacket(chunk.bytes, original, why));
    std::vector<std::string> expected = comparable(original);
    if (adjust) adjust(chunk.number, expected);
    auto ours = c.receivePacket(5);
    BOOST_REQUIRE_MESSAGE(ours, file << " chunk " << chunk.number << ": no reply");
    const std::vector<std::string> got = comparable(*ours);
    auto joined = [](const std::vector<std::string>& v) {
      std::string out;
      for (const auto& x : v) out += "\n    " + x;
      return out;
    };
    BOOST_TEST(got == expected, file << " chunk " << chunk.number << "\n  ours:" << joined(got)
                                     << "\n  original:" << joined(expected));
  }
}

// For asynchronous clients the packet boundaries differ by design (ours pushes mail at once,
// the original holds some until the client sends), so the whole stream of messages is
// compared instead, TIMING echoes left out.
void replayStream(const std::string& file) {
  MOOSDBProcess db({"--moos_community=wiretest"});
  WireTestClient c(db.port());
  std::vector<std::string> expected, got;
  auto keep = [](const std::vector<CMOOSMsg>& msgs, std::vector<std::string>& into) {
    for (const CMOOSMsg& m : msgs)
      if (m.GetMsgType() != MOOS_TIMING && !describesTheDB(m)) into.push_back(describe(m));
  };
  for (const WireVectorChunk& chunk : loadWireVector(file)) {
    if (chunk.from_client) {
      c.sendRaw(chunk.bytes);
    } else {
      std::vector<CMOOSMsg> original;
      std::string why;
      BOOST_REQUIRE(moos::wire::decodePacket(chunk.bytes, original, why));
      keep(original, expected);
    }
    while (auto p = c.receivePacket(0.05)) keep(*p, got);
  }
  while (got.size() < expected.size()) {
    auto p = c.receivePacket(5);
    if (!p) break;
    keep(*p, got);
  }
  BOOST_TEST(got == expected, boost::test_tools::per_element());
}

}  // namespace

BOOST_AUTO_TEST_CASE(async_client_with_the_real_library) {
  replayStream("07-async-client-requests.hex");
}

BOOST_AUTO_TEST_CASE(spec_client_echo_type_lock_and_all) {
  replay("13-spec-client-all-request.hex");
}

BOOST_AUTO_TEST_CASE(sync_client_with_the_real_library) { replay("03-sync-client.hex"); }

BOOST_AUTO_TEST_CASE(sync_server_requests_and_command) {
  replay("21-sync-server-requests.hex", [](int chunk, std::vector<std::string>& expected) {
    // After the wildcard unregister the original still delivers Q_W2, a variable created
    // later, because it keeps the filter; ours removes it (docs/moosdb.md, item 3).
    std::erase_if(expected, [&](const std::string& s) {
      return chunk == 13 && s.find("key=Q_W2") != std::string::npos;
    });
  });
}

BOOST_AUTO_TEST_CASE(duplicate_name) {
  MOOSDBProcess db({"--moos_community=wiretest"});
  WireTestClient first(db.port()), second(db.port());
  const auto a = loadWireVector("11-duplicate-name-first.hex");
  const auto b = loadWireVector("12-duplicate-name-poisoned.hex");
  first.sendRaw(a[0].bytes + a[1].bytes);
  BOOST_REQUIRE(first.receivePacket(5));
  second.sendRaw(b[0].bytes + b[1].bytes);
  auto poison = second.receivePacket(5);
  BOOST_REQUIRE(poison);
  std::vector<CMOOSMsg> original;
  std::string why;
  BOOST_REQUIRE(moos::wire::decodePacket(b[2].bytes, original, why));
  BOOST_TEST(comparable(*poison) == comparable(original));
}
