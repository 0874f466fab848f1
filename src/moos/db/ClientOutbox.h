// The bytes the DB owes one client, already in wire form: complete packets followed by at
// most one open packet that mail is still being added to. Keeping mail encoded means a
// message is encoded once per delivery and the socket gets the whole backlog in one write.
// Large values can be held by reference (addShared), so fan-out does not copy them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "MOOSMsg.h"
#include "OutboundBatch.h"

namespace moos::db {

class ClientOutbox {
 public:
  // An open packet grows to at most this many bytes before the next message starts another,
  // so a long backlog reaches the client as several moderate packets.
  static constexpr size_t kPacketSoftLimit = 4u << 20;
  // Values at least this long are copied into the outbox without the codec's zero-fill.
  static constexpr size_t kLargePayload = 4096;

  // `led_by_null`: packets open with a placeholder NULL message that replyTo() stamps, as
  // every reply to a synchronous client must start with one (spec §5).
  explicit ClientOutbox(bool led_by_null) : led_by_null_(led_by_null) {}

  // Appends one encoded message (from moos::wire::appendMessage) to the open packet.
  void addEncoded(std::string_view message);
  // Encodes into the open packet; returns the message's bytes, valid until the next change.
  std::string_view add(const CMOOSMsg& message);
  // Like add() for a message whose value is `value`, held by reference: `head` carries every
  // other field (its own value is ignored). Returns the encoded head for addEncodedShared().
  std::string_view addShared(const CMOOSMsg& head, std::shared_ptr<const std::string> value);
  void addEncodedShared(std::string_view head, std::shared_ptr<const std::string> value);
  // Queues `message` as a packet of its own, closing any open packet first (used for the
  // WELCOME, which must arrive before anything else and is not a reply).
  void addPacket(const CMOOSMsg& message);
  // Closes the open packet and opens a new one whose first message is `lead` (the TIMING
  // echo of an asynchronous client must lead its packet, spec §6.3).
  void startPacketWith(const CMOOSMsg& lead);
  // Synchronous reply: stamps the leading NULL with `db_time` and closes the packet, opening
  // one first if nothing was held, so every request gets exactly one reply.
  void replyTo(double db_time);
  // Moves every complete packet into `out` (appended). For asynchronous clients the open
  // packet is closed first; a synchronous client's held mail stays until its next request.
  void takeReady(OutboundBatch& out);

  // Wire bytes queued, shared values included.
  size_t bytes() const { return buf_.size() + shared_bytes_; }

 private:
  void open();
  void close();
  void roomFor(size_t message_size);
  void appendHead(std::string_view head, std::shared_ptr<const std::string> value);

  bool led_by_null_;
  std::string buf_;
  std::vector<SharedPiece> shared_;  // values spliced into buf_, ascending offsets
  size_t shared_bytes_ = 0;
  size_t open_start_ = kNoOpen;   // offset of the open packet's header in buf_
  size_t open_shared_bytes_ = 0;  // shared value bytes inside the open packet
  int32_t open_count_ = 0;
  static constexpr size_t kNoOpen = static_cast<size_t>(-1);
};

}  // namespace moos::db
