// PacketDecoder: the same verdicts as the strict codec, and reuse of its pool across
// packets of different sizes.
#include <boost/test/unit_test.hpp>

#include "PacketDecoder.h"
#include "WireCodec.h"

using moos::db::PacketDecoder;

namespace {
std::string packetOf(int n, const std::string& value) {
  std::vector<CMOOSMsg> msgs;
  for (int i = 0; i < n; ++i) msgs.emplace_back(MOOS_NOTIFY, "K" + std::to_string(i), value);
  return moos::wire::encodePacket(msgs);
}
}  // namespace

BOOST_AUTO_TEST_CASE(decodes_and_reuses_pool) {
  PacketDecoder d;
  std::string why;
  BOOST_REQUIRE(d.decode(packetOf(3, "a long value that is not in SSO storage"), why));
  BOOST_TEST(d.messages().size() == 3u);
  BOOST_TEST(d.messages()[2].GetKey() == "K2");
  BOOST_REQUIRE(d.decode(packetOf(1, "b"), why));
  BOOST_REQUIRE_EQUAL(d.messages().size(), 1u);
  BOOST_TEST(d.messages()[0].GetString() == "b");
  BOOST_REQUIRE(d.decode(packetOf(0, ""), why));
  BOOST_TEST(d.messages().empty());
}

BOOST_AUTO_TEST_CASE(refuses_what_the_codec_refuses) {
  const std::string good = packetOf(2, "v");
  std::vector<std::string> bad;
  bad.push_back(good.substr(0, 5));                // header truncated
  bad.push_back(good.substr(0, good.size() - 1));  // length field mismatch
  std::string compressed = good;
  compressed[8] = 1;
  bad.push_back(compressed);
  std::string count = good;
  count[4] = 3;  // three messages claimed, two present
  bad.push_back(count);
  std::string huge_count = good;
  huge_count[7] = 0x40;
  bad.push_back(huge_count);
  std::string extra = good + "xyz";
  extra[0] = static_cast<char>(extra.size());
  bad.push_back(extra);  // bytes left over
  PacketDecoder d;
  for (const std::string& b : bad) {
    std::string why1, why2;
    std::vector<CMOOSMsg> strict;
    BOOST_TEST(!moos::wire::decodePacket(b, strict, why1));
    BOOST_TEST(!d.decode(b, why2));
    BOOST_TEST(!why2.empty());
    BOOST_TEST(d.messages().empty());
  }
}
