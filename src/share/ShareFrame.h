// The bytes pShare puts in one LCM message (docs/pshare.md, "Frame"): a 20-byte header
// (magic "PSH1", the sender's 64-bit id, its sequence number on this channel, both
// little-endian) followed by one or more CMOOSMsgs in the MOOS V10 layout (wire-protocol.md
// §3.3), keys already renamed. Messages keep their data type, source, aux source, community
// and time; the sequence lets a receiver count losses and drop duplicates. Several messages
// for one channel ride in one frame, so a burst costs one datagram, not one per message.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "MOOSMsg.h"

struct ShareFrame {
  uint64_t sender = 0;
  uint64_t sequence = 0;
  std::vector<CMOOSMsg> msgs;  // at least one
};

inline constexpr size_t kShareFrameHeader = 20;

// A frame is built in place: the header, then each message appended.
void startShareFrame(std::string& out, uint64_t sender, uint64_t sequence);
void appendShareMessage(std::string& out, const CMOOSMsg& msg);
std::string encodeShareFrame(uint64_t sender, uint64_t sequence, const CMOOSMsg& msg);
// Nothing (with `why`) for anything but exactly one well-formed frame.
std::optional<ShareFrame> decodeShareFrame(std::string_view bytes, std::string& why);
