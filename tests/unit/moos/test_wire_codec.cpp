// The codec's own rules: the banner, fields surviving encoding, the decoder's refusal of
// damaged packets, single-value framing. (The real MOOSDB's captured bytes:
// test_wire_vectors.)
#include <boost/test/unit_test.hpp>
#include <cstring>
#include <string>

#include "WireCodec.h"

using namespace moos::wire;

BOOST_AUTO_TEST_CASE(banner_rules_match_the_reference_server) {
  BOOST_CHECK_EQUAL(banner().size(), 32u);
  BOOST_CHECK(bannerAccepted(banner()));
  std::string lower = banner();
  for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  BOOST_CHECK(bannerAccepted(lower));  // vector 09
  std::string old = "ELKS CAN'T DANCE 30/7/10";
  old.resize(32, '\0');
  BOOST_CHECK(!bannerAccepted(old));  // vector 08
  BOOST_CHECK(!bannerAccepted(std::string(32, '\0')));
  BOOST_CHECK(!bannerAccepted(std::string(32, 'x')));
}

BOOST_AUTO_TEST_CASE(message_fields_survive_encoding) {
  CMOOSMsg m(MOOS_NOTIFY, "BIN", "\x00\x01\x7f\x80\xff", 5, 12.5);
  m.m_sSrc = "pub";
  m.m_sSrcAux = "aux";
  m.m_nID = 7;
  m.m_dfVal2 = 3.25;
  std::vector<CMOOSMsg> in{m, CMOOSMsg(MOOS_NOTIFY, "X", 2.5, 1.0)};
  std::string bytes = encodePacket(in);
  BOOST_CHECK_EQUAL(bytes.size(), 9 + in[0].GetSizeInBytesWhenSerialised() +
                                      in[1].GetSizeInBytesWhenSerialised());
  std::vector<CMOOSMsg> out;
  std::string why;
  BOOST_REQUIRE(decodePacket(bytes, out, why));
  BOOST_REQUIRE_EQUAL(out.size(), 2u);
  BOOST_CHECK(out[0] == in[0]);
  BOOST_CHECK(out[1] == in[1]);
  BOOST_CHECK(out[0].IsBinary());
  BOOST_CHECK_EQUAL(out[0].GetBinaryDataSize(), 5u);
}

BOOST_AUTO_TEST_CASE(damaged_packets_are_refused_with_a_reason) {
  std::vector<CMOOSMsg> one{CMOOSMsg(MOOS_NOTIFY, "X", std::string("hello"), 1.0)};
  const std::string good = encodePacket(one);
  std::string why;
  uint32_t total = 0;

  // Length prefixes below 9, negative, and above the limit are Bad, not NeedMore.
  for (int32_t len : {0, 8, -1, -2147483647 - 1, 2147483647}) {
    std::string b(reinterpret_cast<const char*>(&len), 4);
    BOOST_CHECK(framePacket(b, kDefaultMaxPacket, total, why) == FrameStatus::Bad);
    BOOST_CHECK(!why.empty());
  }
  BOOST_CHECK(framePacket(good.substr(0, 3), kDefaultMaxPacket, total, why) ==
              FrameStatus::NeedMore);
  BOOST_CHECK(framePacket(good.substr(0, 20), kDefaultMaxPacket, total, why) ==
              FrameStatus::NeedMore);

  // Every truncation of the body, and every single-byte corruption of a length field.
  std::vector<CMOOSMsg> out;
  for (size_t cut = 0; cut < good.size(); ++cut) {
    out.clear();
    BOOST_CHECK(!decodePacket(std::string_view(good).substr(0, cut), out, why));
  }
  std::string bad = good;
  bad[4] = 5;  // message count 5 in a one-message packet
  BOOST_CHECK(!decodePacket(bad, out, why));
  bad = good;
  bad[8] = 1;  // compression byte
  BOOST_CHECK(!decodePacket(bad, out, why));
  bad = good;
  bad[9] = static_cast<char>(0xff);  // message length far too large
  BOOST_CHECK(!decodePacket(bad, out, why));
  bad = good;
  bad[23] = 0x7f;  // a string length past the message end
  BOOST_CHECK(!decodePacket(bad, out, why));
}

BOOST_AUTO_TEST_CASE(single_value_frame_found_once_every_byte_before_the_value_is_in) {
  CMOOSMsg m(MOOS_NOTIFY, "IMAGE", std::string(1000, '\x5a'), 3.5);
  m.m_cDataType = MOOS_BINARY_STRING;
  m.m_sSrc = "camera";
  m.m_sSrcAux = "lens";
  m.m_nID = 11;
  m.m_dfVal2 = -2;
  const std::string p = encodePacket(std::vector<CMOOSMsg>{m});
  const auto total = static_cast<uint32_t>(p.size());
  const size_t value_at = p.size() - m.m_sVal.size();
  for (size_t cut = 0; cut <= p.size(); ++cut) {
    CMOOSMsg head;
    size_t at = 0;
    const bool found = frameSingleValue(std::string_view(p).substr(0, cut), total, head, at);
    BOOST_TEST_CONTEXT("cut at " << cut) {
      BOOST_TEST(found == (cut >= value_at));
      if (!found) continue;
      BOOST_TEST(at == value_at);
      head.m_sVal = m.m_sVal;
      BOOST_CHECK(head == m);
      BOOST_TEST(head.m_nID == 11);
      BOOST_TEST(head.m_sSrcAux == "lens");
    }
  }
}

BOOST_AUTO_TEST_CASE(single_value_frame_refuses_other_shapes) {
  CMOOSMsg m(MOOS_NOTIFY, "X", std::string(100, 'v'), 1.0);
  CMOOSMsg head;
  size_t at = 0;
  // Two messages: the value does not end the packet.
  const std::string two = encodePacket(std::vector<CMOOSMsg>{m, m});
  BOOST_TEST(!frameSingleValue(two, static_cast<uint32_t>(two.size()), head, at));
  // Bytes after the value inside the message (legal, skipped by decoders).
  std::string trailing = encodePacket(std::vector<CMOOSMsg>{m});
  trailing += "tail";
  const int32_t plen = static_cast<int32_t>(trailing.size()), mlen = plen - 9;
  std::memcpy(trailing.data(), &plen, 4);
  std::memcpy(trailing.data() + 9, &mlen, 4);
  std::vector<CMOOSMsg> out;
  std::string why;
  BOOST_REQUIRE(decodePacket(trailing, out, why));
  BOOST_TEST(!frameSingleValue(trailing, static_cast<uint32_t>(trailing.size()), head, at));
  // A total that disagrees with the length prefix, and a compressed packet.
  const std::string one = encodePacket(std::vector<CMOOSMsg>{m});
  BOOST_TEST(!frameSingleValue(one, static_cast<uint32_t>(one.size() + 1), head, at));
  std::string compressed = one;
  compressed[8] = 1;
  BOOST_TEST(!frameSingleValue(compressed, static_cast<uint32_t>(one.size()), head, at));
  BOOST_TEST(frameSingleValue(one, static_cast<uint32_t>(one.size()), head, at));
}
