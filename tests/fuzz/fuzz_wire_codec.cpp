// libFuzzer target for the V10 codec and the DB's pooled decoder: any bytes must be
// refused or decoded without crashing, both decoders must agree, and whatever decodes must
// survive an encode/decode round trip unchanged. The DB's direct-read framing
// (frameSingleValue) must only claim packets that decode to the head it found, at every
// cut of the packet.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "PacketDecoder.h"
#include "WireCodec.h"

namespace {
void check(bool ok) {
  if (!ok) std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view in(reinterpret_cast<const char*>(data), size);
  moos::wire::bannerAccepted(in.substr(0, moos::wire::kBannerSize));

  uint32_t total = 0;
  std::string why;
  if (moos::wire::framePacket(in, 1u << 20, total, why) != moos::wire::FrameStatus::Complete)
    return 0;
  const std::string_view packet = in.substr(0, total);
  std::vector<CMOOSMsg> strict;
  const bool ok = moos::wire::decodePacket(packet, strict, why);
  moos::db::PacketDecoder pooled;
  check(pooled.decode(packet, why) == ok);
  for (size_t cut : {packet.size(), packet.size() / 2, packet.size() - 1}) {
    CMOOSMsg head;
    size_t value_at = 0;
    if (!moos::wire::frameSingleValue(packet.substr(0, cut), total, head, value_at)) continue;
    // Claimed: the value ends the packet and the rest of the packet is a valid message
    // whenever the value bytes are (any bytes are a valid value).
    check(value_at <= cut && value_at <= packet.size());
    head.m_sVal.assign(packet.substr(value_at));
    check(ok && strict.size() == 1);
    check(moos::wire::encodePacket(std::vector<CMOOSMsg>{head}) ==
          moos::wire::encodePacket(strict));
  }
  if (!ok) return 0;
  // Messages are compared through their encodings: a NaN double must compare equal to itself.
  auto view = pooled.messages();
  check(view.size() == strict.size());
  const std::string again = moos::wire::encodePacket(strict);
  check(moos::wire::encodePacket(view) == again);

  std::vector<CMOOSMsg> round;
  check(moos::wire::decodePacket(again, round, why));
  check(moos::wire::encodePacket(round) == again);
  // A second decode into the same pool (the DB's steady state) gives the same result.
  check(pooled.decode(again, why));
  check(moos::wire::encodePacket(pooled.messages()) == again);
  return 0;
}
