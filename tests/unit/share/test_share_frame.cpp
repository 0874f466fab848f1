// pShare's frame (golden bytes, every data type, damaged input), the per-sender sequence
// bookkeeping, and how routes map onto LCM URLs and channels (docs/pshare.md).
#include <boost/test/unit_test.hpp>

#include "SequenceTracker.h"
#include "ShareChannel.h"
#include "ShareFrame.h"
#include "ShareTestResolver.h"

namespace {

CMOOSMsg small() {
  CMOOSMsg m;
  m.m_nID = 7;
  m.m_cMsgType = MOOS_NOTIFY;
  m.m_cDataType = MOOS_STRING;
  m.m_sSrc = "a";
  m.m_sOriginatingCommunity = "c";
  m.m_sKey = "K";
  m.m_dfTime = 1.0;
  m.m_dfVal = 0;
  m.m_dfVal2 = 0;
  m.m_sVal = "v";
  return m;
}

}  // namespace

BOOST_AUTO_TEST_CASE(frame_golden_bytes) {
  const std::string f = encodeShareFrame(0x0102030405060708ull, 9, small());
  const unsigned char
      expected[] = {'P', 'S', 'H', '1', 8,   7, 6,    5,    4,   3,   2, 1,
                    9,   0,   0,   0,   0,   0, 0,    0,               // header
                    58,  0,   0,   0,   7,   0, 0,    0,    'N', 'S',  // len, id, types
                    1,   0,   0,   0,   'a', 0, 0,    0,    0,   1,   0, 0,
                    0,   'c', 1,   0,   0,   0, 'K',  // src, aux, comm, key
                    0,   0,   0,   0,   0,   0, 0xf0, 0x3f, 0,   0,   0, 0,
                    0,   0,   0,   0,   0,   0, 0,    0,    0,   0,   0, 0,  // doubles
                    1,   0,   0,   0,   'v'};
  BOOST_TEST(f == std::string(reinterpret_cast<const char*>(expected), sizeof expected));
}

BOOST_AUTO_TEST_CASE(frames_keep_type_source_aux_community_and_time) {
  CMOOSMsg d(MOOS_NOTIFY, "SPEED", 1.25, 1700000000.5);
  d.m_sSrc = "pHelmIvP";
  d.m_sSrcAux = "waypt_survey";
  d.m_sOriginatingCommunity = "henry";
  CMOOSMsg s(MOOS_NOTIFY, "NODE_REPORT", std::string("NAME=henry,X=1,Y=2"), 12.5);
  s.m_sSrc = "pNodeReporter";
  const std::string blob("\0\x01\xff bytes", 9);
  CMOOSMsg b(MOOS_NOTIFY, "BLOB", blob.data(), blob.size(), 3.0);
  b.m_sSrc = "iSonar";
  for (const CMOOSMsg& m : {d, s, b}) {
    std::string why;
    auto back = decodeShareFrame(encodeShareFrame(42, 1000, m), why);
    BOOST_REQUIRE_MESSAGE(back, why);
    BOOST_TEST(back->sender == 42u);
    BOOST_TEST(back->sequence == 1000u);
    BOOST_REQUIRE(back->msgs.size() == 1u);
    BOOST_TEST((back->msgs[0] == m));
  }
  std::string why;
  BOOST_TEST(decodeShareFrame(encodeShareFrame(1, 1, b), why)->msgs.at(0).IsBinary());
}

BOOST_AUTO_TEST_CASE(several_messages_in_one_frame) {
  std::string f;
  startShareFrame(f, 5, 6);
  CMOOSMsg a = small(), b = small();
  b.m_sKey = "L";
  b.m_cDataType = MOOS_DOUBLE;
  b.m_dfVal = 2.5;
  b.m_sVal.clear();
  appendShareMessage(f, a);
  appendShareMessage(f, b);
  BOOST_TEST(f.size() == kShareFrameHeader + a.GetSizeInBytesWhenSerialised() +
                             b.GetSizeInBytesWhenSerialised());
  std::string why;
  auto back = decodeShareFrame(f, why);
  BOOST_REQUIRE_MESSAGE(back, why);
  BOOST_REQUIRE(back->msgs.size() == 2u);
  BOOST_TEST(back->msgs[0].GetKey() == "K");
  BOOST_TEST(back->msgs[1].GetDouble() == 2.5);
}

BOOST_AUTO_TEST_CASE(damaged_frames_are_refused) {
  const std::string good = encodeShareFrame(1, 2, small());
  std::string why;
  BOOST_TEST(!decodeShareFrame("", why));
  BOOST_TEST(!decodeShareFrame("XSH1" + good.substr(4), why));
  BOOST_TEST(why == "not a pShare frame");
  BOOST_TEST(!decodeShareFrame(good.substr(0, good.size() - 1), why));  // truncated
  BOOST_TEST(!decodeShareFrame(good + "x", why));  // a stray byte is no message
  BOOST_TEST(!decodeShareFrame(good.substr(0, kShareFrameHeader), why));
  BOOST_TEST(why == "a frame without a message");
  // A raw CMOOSMsg datagram of the original pShare is not a frame of ours.
  BOOST_TEST(!decodeShareFrame(good.substr(kShareFrameHeader), why));
}

BOOST_AUTO_TEST_CASE(sequence_in_order_counts_nothing) {
  SequenceTracker t;
  for (uint64_t s = 5; s < 105; ++s)  // joined mid-stream: 1..4 are not lost
    BOOST_TEST((t.accept(1, "ch", s) == SequenceTracker::Verdict::Fresh));
  BOOST_TEST(t.lost() == 0u);
  BOOST_TEST(t.duplicates() == 0u);
}

BOOST_AUTO_TEST_CASE(sequence_duplicates_dropped_gaps_lost_late_frames_forgiven) {
  SequenceTracker t;
  t.accept(1, "ch", 1);
  t.accept(1, "ch", 2);
  BOOST_TEST((t.accept(1, "ch", 2) == SequenceTracker::Verdict::Duplicate));
  BOOST_TEST((t.accept(1, "ch", 5) == SequenceTracker::Verdict::Fresh));
  BOOST_TEST(t.lost() == 2u);  // 3 and 4
  BOOST_TEST((t.accept(1, "ch", 3) == SequenceTracker::Verdict::Late));
  BOOST_TEST(t.lost() == 1u);
  BOOST_TEST((t.accept(1, "ch", 3) == SequenceTracker::Verdict::Duplicate));
  BOOST_TEST(t.duplicates() == 2u);
  BOOST_TEST(t.late() == 1u);
  // Far behind the window: dropped.
  t.accept(1, "ch", 200);
  BOOST_TEST((t.accept(1, "ch", 4) == SequenceTracker::Verdict::Duplicate));
}

BOOST_AUTO_TEST_CASE(sequence_streams_are_per_sender_and_channel) {
  SequenceTracker t;
  t.accept(1, "a", 10);
  BOOST_TEST((t.accept(2, "a", 10) == SequenceTracker::Verdict::Fresh));  // a restarted sender
  BOOST_TEST((t.accept(1, "b", 10) == SequenceTracker::Verdict::Fresh));
  BOOST_TEST(t.streams() == 3u);
  BOOST_TEST(t.lost() == 0u);
}

BOOST_AUTO_TEST_CASE(point_routes_on_udpm_ttl_by_host) {
  TransportSettings udpm;
  LcmEndpoint e = sendEndpoint(testRoute("localhost:9201"), udpm);
  BOOST_TEST(e.url == "udpm://239.255.76.67:9201?ttl=0&recv_buf_size=4194304");
  BOOST_TEST(e.channel == "pshare/127.0.0.1:9201");
  e = sendEndpoint(testRoute("192.168.1.5:9200"), udpm);
  BOOST_TEST(e.url == "udpm://239.255.76.67:9200?ttl=1&recv_buf_size=4194304");
  BOOST_TEST(e.channel == "pshare/192.168.1.5:9200");
  // A listener shares the LCM instance of loopback sends to its port.
  e = listenEndpoint(testRoute("localhost:9201"), udpm);
  BOOST_TEST(e.url == "udpm://239.255.76.67:9201?ttl=0&recv_buf_size=4194304");
  BOOST_TEST(e.channel == "pshare/[0-9.]+:9201");
}

BOOST_AUTO_TEST_CASE(multicast_routes_on_their_group) {
  TransportSettings udpm;
  LcmEndpoint e = sendEndpoint(testRoute("multicast_8"), udpm);
  BOOST_TEST(e.url == "udpm://224.1.1.11:24468?ttl=1&recv_buf_size=4194304");
  BOOST_TEST(e.channel == "pshare/224.1.1.11:24468");
  BOOST_TEST(listenEndpoint(testRoute("multicast_8"), udpm).channel ==
             "pshare/224\\.1\\.1\\.11:24468");
}

BOOST_AUTO_TEST_CASE(tcpq_sends_everything_through_the_hub) {
  std::string error;
  auto s = TransportSettings::parse("tcpq://localhost:7701", testResolver(), error);
  BOOST_REQUIRE(s);
  BOOST_TEST(s->text() == "tcpq://127.0.0.1:7701");  // resolved: LCM 1.3.1 would not
  BOOST_TEST(sendEndpoint(testRoute("192.168.1.5:9200"), *s).url == "tcpq://127.0.0.1:7701");
  BOOST_TEST(sendEndpoint(testRoute("multicast_8"), *s).channel == "pshare/224.1.1.11:24468");
  BOOST_TEST(TransportSettings::parse("tcpq", testResolver(), error)->hub == "127.0.0.1:7700");
  BOOST_TEST(TransportSettings::parse("", testResolver(), error)->text() == "udpm");
  BOOST_TEST(!TransportSettings::parse("zmq://x", testResolver(), error));
  BOOST_TEST(error == "transport must be udpm, tcpq or tcpq://HOST:PORT, not \"zmq://x\"");
  BOOST_TEST(!TransportSettings::parse("tcpq://nohost:1", testResolver(), error));
  BOOST_TEST(error == "failed name lookup on nohost");
}

BOOST_AUTO_TEST_CASE(channels_name_the_route) {
  std::string ip;
  unsigned port = 0;
  BOOST_TEST(parseShareChannel("pshare/10.0.0.2:9200", ip, port));
  BOOST_TEST(ip == "10.0.0.2");
  BOOST_TEST(port == 9200u);
  BOOST_TEST(!parseShareChannel("NODE_REPORT", ip, port));
  BOOST_TEST(!parseShareChannel("pshare/10.0.0.2", ip, port));
  BOOST_TEST(!parseShareChannel("pshare/10.0.0.2:99999", ip, port));
}
