// The MOOS V10 wire format (docs/wire-protocol.md, spec §2-3): the 32-byte banner, packets
// (length, count, compression byte, messages) and messages, all little-endian. Encoding
// appends to a caller-owned buffer so a whole outbox becomes one allocation; decoding is
// strict (every length checked against its container) and never trusts a length field.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "MOOSMsg.h"

namespace moos::wire {

inline constexpr std::string_view kBannerText = "ELKS CAN'T DANCE 2/8/10";
inline constexpr size_t kBannerSize = 32;
inline constexpr size_t kPacketHeaderSize = 9;   // total_len, msg_count, compressed
inline constexpr size_t kMinMessageSize = 54;    // a message with every string empty
inline constexpr size_t kDefaultMaxPacket = 64u << 20;

// The banner bytes a client sends first: the text padded with NULs to 32 bytes.
std::string banner();
// The server's test (spec §3.1): the text before the first NUL equals the banner,
// compared case-insensitively.
bool bannerAccepted(std::string_view received32);

void appendMessage(std::string& out, const CMOOSMsg& msg);

// Builds one packet in place: reserve the header, add messages, then finish() patches the
// length and count. Several packets may be built back to back in the same buffer.
class PacketWriter {
 public:
  explicit PacketWriter(std::string& out);
  void add(const CMOOSMsg& msg);
  size_t count() const { return count_; }
  void finish();

 private:
  std::string& out_;
  size_t start_;
  int32_t count_ = 0;
};

template <class Range>
std::string encodePacket(const Range& messages) {
  std::string out;
  PacketWriter writer(out);
  for (const CMOOSMsg& m : messages) writer.add(m);
  writer.finish();
  return out;
}

enum class FrameStatus { NeedMore, Complete, Bad };

// Looks at the start of a byte stream. Complete: `total_len` is the size of the first packet
// and all of it is in `buffered`. NeedMore: more bytes are needed (total_len set once the
// length prefix is in). Bad: the length prefix is impossible (< 9 or > max_packet) and `why`
// says so.
FrameStatus framePacket(std::string_view buffered, size_t max_packet, uint32_t& total_len,
                        std::string& why);

// Decodes one whole packet (its length prefix included). Returns false with `why` set on any
// inconsistency; `out` then holds the messages decoded before the damage.
bool decodePacket(std::string_view packet, std::vector<CMOOSMsg>& out, std::string& why);

// For a server that receives a large value straight into its own buffer instead of copying
// it out of the packet: true when `buffered`, the start of a packet of `total` bytes, holds a
// packet of exactly one uncompressed message whose value ends the packet, and every byte
// before the value. `head` then has every field but the value, which occupies bytes
// [value_at, total) of the packet. False otherwise (or not yet): decode the whole packet.
bool frameSingleValue(std::string_view buffered, uint32_t total, CMOOSMsg& head,
                      size_t& value_at);

// Decodes one message from the front of `in` and advances `in` past it (by its msg_len).
bool decodeMessage(std::string_view& in, CMOOSMsg& msg, std::string& why);

}  // namespace moos::wire
