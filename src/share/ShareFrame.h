// The bytes pShare puts in one LCM message (docs/pshare.md, "Frame"): a 20-byte header
// (magic "PSH1", the sender's 64-bit id, its sequence number on this channel, both
// little-endian) followed by one CMOOSMsg in the MOOS V10 layout (wire-protocol.md §3.3),
// key already renamed. The message keeps its data type, source, aux source, community and
// time; the sequence lets a receiver count losses and drop duplicates.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "MOOSMsg.h"

struct ShareFrame {
  uint64_t sender = 0;
  uint64_t sequence = 0;
  CMOOSMsg msg;
};

inline constexpr size_t kShareFrameHeader = 20;

std::string encodeShareFrame(uint64_t sender, uint64_t sequence, const CMOOSMsg& msg);
// Nothing (with `why`) for anything but exactly one well-formed frame.
std::optional<ShareFrame> decodeShareFrame(std::string_view bytes, std::string& why);
