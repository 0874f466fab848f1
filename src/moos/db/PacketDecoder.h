// Decodes packets into a pool of messages that is reused from packet to packet: decoding
// assigns into strings that already have capacity, and DBCore hands stored values' buffers
// back by move assignment, so steady traffic decodes without allocating.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "MOOSMsg.h"

namespace moos::db {

class PacketDecoder {
 public:
  // Decodes one whole packet (length prefix included) as strictly as
  // moos::wire::decodePacket; returns false with `why` set on any inconsistency.
  bool decode(std::string_view packet, std::string& why);
  std::span<CMOOSMsg> messages() { return {pool_.data(), count_}; }

 private:
  std::vector<CMOOSMsg> pool_;
  size_t count_ = 0;
};

}  // namespace moos::db
