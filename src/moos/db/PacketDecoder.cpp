#include "PacketDecoder.h"

#include "WireCodec.h"

namespace moos::db {
namespace {
int32_t readInt32(const char* p) {
  const auto* b = reinterpret_cast<const unsigned char*>(p);
  return static_cast<int32_t>(static_cast<uint32_t>(b[0]) | static_cast<uint32_t>(b[1]) << 8 |
                              static_cast<uint32_t>(b[2]) << 16 |
                              static_cast<uint32_t>(b[3]) << 24);
}
}  // namespace

bool PacketDecoder::decode(std::string_view packet, std::string& why) {
  count_ = 0;
  if (packet.size() < wire::kPacketHeaderSize) {
    why = "packet header truncated";
    return false;
  }
  const int32_t total = readInt32(packet.data());
  const int32_t count = readInt32(packet.data() + 4);
  if (total < 0 || static_cast<size_t>(total) != packet.size()) {
    why = "packet length field " + std::to_string(total) + " does not match " +
          std::to_string(packet.size()) + " bytes";
    return false;
  }
  if (packet[8] != 0) {
    why = "compressed packets are not supported";
    return false;
  }
  std::string_view rest = packet.substr(wire::kPacketHeaderSize);
  if (count < 0 || static_cast<size_t>(count) > rest.size() / wire::kMinMessageSize) {
    why = "message count " + std::to_string(count) + " impossible for a " +
          std::to_string(packet.size()) + "-byte packet";
    return false;
  }
  if (pool_.size() < static_cast<size_t>(count)) pool_.resize(static_cast<size_t>(count));
  for (int32_t i = 0; i < count; ++i) {
    if (!wire::decodeMessage(rest, pool_[static_cast<size_t>(i)], why)) {
      why = "message " + std::to_string(i) + ": " + why;
      return false;
    }
  }
  if (!rest.empty()) {
    why = std::to_string(rest.size()) + " bytes left over after " + std::to_string(count) +
          " messages";
    return false;
  }
  count_ = static_cast<size_t>(count);
  return true;
}

}  // namespace moos::db
