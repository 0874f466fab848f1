// ClientOutbox: packets as the wire expects them, NULL-led synchronous replies, lead
// messages, and held mail kept back for synchronous clients.
#include <boost/test/unit_test.hpp>

#include "ClientOutbox.h"
#include "DecodedMail.h"
#include "WireCodec.h"

using moos::db::ClientOutbox;

namespace {
std::vector<std::vector<CMOOSMsg>> packets(const std::string& bytes) {
  return decodedPackets(bytes);
}
std::string take(ClientOutbox& box) {
  moos::db::OutboundBatch batch;
  box.takeReady(batch);
  return batch.flatten();
}
std::string encoded(double v) {
  std::string s;
  moos::wire::appendMessage(s, CMOOSMsg(MOOS_NOTIFY, "X", v));
  return s;
}
}  // namespace

BOOST_AUTO_TEST_CASE(async_batches_into_one_packet) {
  ClientOutbox box(false);
  box.addEncoded(encoded(1));
  box.addEncoded(encoded(2));
  std::string out = take(box);
  auto p = packets(out);
  BOOST_REQUIRE_EQUAL(p.size(), 1u);
  BOOST_TEST(p[0].size() == 2u);
  BOOST_TEST(box.bytes() == 0u);
}

BOOST_AUTO_TEST_CASE(lead_message_starts_a_packet) {
  ClientOutbox box(false);
  box.addEncoded(encoded(1));
  box.startPacketWith(CMOOSMsg(MOOS_TIMING, "_async_timing", 0.0));
  box.addEncoded(encoded(2));
  std::string out = take(box);
  auto p = packets(out);
  BOOST_REQUIRE_EQUAL(p.size(), 2u);
  BOOST_TEST(p[1][0].GetMsgType() == MOOS_TIMING);
  BOOST_TEST(p[1][1].GetDouble() == 2.0);
}

BOOST_AUTO_TEST_CASE(sync_holds_mail_until_reply) {
  ClientOutbox box(true);
  box.addPacket(CMOOSMsg(MOOS_WELCOME, "", 0.0));
  box.addEncoded(encoded(1));
  std::string out = take(box);
  BOOST_TEST(packets(out).size() == 1u);  // the welcome only; X=1 is held
  box.replyTo(42.0);
  box.replyTo(43.0);
  out = take(box);
  auto p = packets(out);
  BOOST_REQUIRE_EQUAL(p.size(), 2u);
  BOOST_REQUIRE_EQUAL(p[0].size(), 2u);
  BOOST_TEST(p[0][0].GetMsgType() == MOOS_NULL_MSG);
  BOOST_TEST(p[0][0].GetDouble() == 42.0);
  BOOST_TEST(p[0][1].GetDouble() == 1.0);
  BOOST_TEST(p[1].size() == 1u);
  BOOST_TEST(p[1][0].GetDouble() == 43.0);
}

BOOST_AUTO_TEST_CASE(long_backlog_split_into_moderate_packets) {
  ClientOutbox box(false);
  std::string big;
  moos::wire::appendMessage(big, CMOOSMsg(MOOS_NOTIFY, "B", std::string(1 << 20, 'b')));
  for (int i = 0; i < 10; ++i) box.addEncoded(big);
  std::string out = take(box);
  auto p = packets(out);
  BOOST_TEST(p.size() >= 3u);
  size_t n = 0;
  for (auto& packet : p) n += packet.size();
  BOOST_TEST(n == 10u);
}

BOOST_AUTO_TEST_CASE(shared_values_spliced_in_place) {
  ClientOutbox box(false);
  auto value = std::make_shared<const std::string>(100000, 'v');
  CMOOSMsg head(MOOS_NOTIFY, "BIG", std::string());
  head.m_cDataType = MOOS_BINARY_STRING;
  box.addEncoded(encoded(1));
  std::string_view h = box.addShared(head, value);
  const std::string copy(h);
  box.addEncoded(encoded(2));
  BOOST_TEST(box.bytes() > value->size());
  moos::db::OutboundBatch batch;
  box.takeReady(batch);
  BOOST_TEST(batch.pieces.size() == 1u);
  BOOST_TEST(batch.size() == batch.flatten().size());
  auto p = packets(batch.flatten());
  BOOST_REQUIRE_EQUAL(p.size(), 1u);
  BOOST_REQUIRE_EQUAL(p[0].size(), 3u);
  BOOST_TEST(p[0][1].GetString() == *value);
  BOOST_TEST(p[0][1].IsBinary());
  BOOST_TEST(p[0][2].GetDouble() == 2.0);
  // The same head and value for a second subscriber.
  ClientOutbox other(true);
  other.addEncodedShared(copy, value);
  other.replyTo(5.0);
  auto q = packets(take(other));
  BOOST_REQUIRE_EQUAL(q.size(), 1u);
  BOOST_TEST(q[0][1].GetString() == *value);
}
