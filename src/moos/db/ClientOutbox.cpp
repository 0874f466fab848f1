#include "ClientOutbox.h"

#include <cstring>

#include "WireCodec.h"

namespace moos::db {
namespace {

CMOOSMsg nullMessage(double db_time) {
  CMOOSMsg m;
  m.m_cMsgType = MOOS_NULL_MSG;
  m.m_cDataType = MOOS_DOUBLE;
  m.m_dfVal = db_time;
  return m;
}

void putInt32(char* p, int32_t v) {
  // Written byte by byte so it is little-endian on any host (spec §2).
  unsigned char b[4] = {static_cast<unsigned char>(v), static_cast<unsigned char>(v >> 8),
                        static_cast<unsigned char>(v >> 16), static_cast<unsigned char>(v >> 24)};
  std::memcpy(p, b, 4);
}

// Every field of `m` but its value, which encodes as an empty string.
CMOOSMsg withoutValue(const CMOOSMsg& m) {
  CMOOSMsg head;
  head.m_nID = m.m_nID;
  head.m_cMsgType = m.m_cMsgType;
  head.m_cDataType = m.m_cDataType;
  head.m_sSrc = m.m_sSrc;
  head.m_sSrcAux = m.m_sSrcAux;
  head.m_sOriginatingCommunity = m.m_sOriginatingCommunity;
  head.m_sKey = m.m_sKey;
  head.m_dfTime = m.m_dfTime;
  head.m_dfVal = m.m_dfVal;
  head.m_dfVal2 = m.m_dfVal2;
  return head;
}

// Encodes `m` without its value, with msg_len (first field) and the value's length prefix
// (last 4 bytes, spec §3.3) already counting a value of `value_size` bytes.
void appendWithoutValue(std::string& out, const CMOOSMsg& m, size_t value_size) {
  const size_t at = out.size();
  wire::appendMessage(out, withoutValue(m));
  putInt32(out.data() + at, static_cast<int32_t>(out.size() - at + value_size));
  putInt32(out.data() + out.size() - 4, static_cast<int32_t>(value_size));
}

}  // namespace

void ClientOutbox::open() {
  open_start_ = buf_.size();
  open_count_ = 0;
  open_shared_bytes_ = 0;
  buf_.resize(buf_.size() + wire::kPacketHeaderSize);
  if (led_by_null_) {
    wire::appendMessage(buf_, nullMessage(-1));
    ++open_count_;
  }
}

void ClientOutbox::close() {
  if (open_start_ == kNoOpen) return;
  char* header = buf_.data() + open_start_;
  putInt32(header, static_cast<int32_t>(buf_.size() - open_start_ + open_shared_bytes_));
  putInt32(header + 4, open_count_);
  header[8] = 0;
  open_start_ = kNoOpen;
  open_count_ = 0;
  open_shared_bytes_ = 0;
}

void ClientOutbox::roomFor(size_t message_size) {
  if (open_start_ != kNoOpen && !led_by_null_ &&
      buf_.size() - open_start_ + open_shared_bytes_ + message_size > kPacketSoftLimit)
    close();
  if (open_start_ == kNoOpen) open();
}

void ClientOutbox::addEncoded(std::string_view message) {
  roomFor(message.size());
  buf_.append(message);
  ++open_count_;
}

std::string_view ClientOutbox::add(const CMOOSMsg& message) {
  roomFor(message.GetSizeInBytesWhenSerialised());
  const size_t at = buf_.size();
  if (message.m_sVal.size() < kLargePayload) {
    wire::appendMessage(buf_, message);
  } else {
    // The codec sizes its output with resize(), which zero-fills: for a large value that is
    // a second pass over it, so the value is appended with a plain copy instead.
    appendWithoutValue(buf_, message, message.m_sVal.size());
    buf_.append(message.m_sVal);
  }
  ++open_count_;
  return std::string_view(buf_).substr(at);
}

void ClientOutbox::appendHead(std::string_view head, std::shared_ptr<const std::string> value) {
  roomFor(head.size() + value->size());
  buf_.append(head);
  shared_bytes_ += value->size();
  open_shared_bytes_ += value->size();
  shared_.push_back({buf_.size(), std::move(value)});
  ++open_count_;
}

std::string_view ClientOutbox::addShared(const CMOOSMsg& head,
                                         std::shared_ptr<const std::string> value) {
  std::string encoded;
  appendWithoutValue(encoded, head, value->size());
  appendHead(encoded, std::move(value));
  const size_t len = encoded.size();
  return std::string_view(buf_).substr(buf_.size() - len);
}

void ClientOutbox::addEncodedShared(std::string_view head,
                                    std::shared_ptr<const std::string> value) {
  appendHead(head, std::move(value));
}

void ClientOutbox::addPacket(const CMOOSMsg& message) {
  close();
  wire::PacketWriter writer(buf_);
  writer.add(message);
  writer.finish();
}

void ClientOutbox::startPacketWith(const CMOOSMsg& lead) {
  close();
  open();
  wire::appendMessage(buf_, lead);
  ++open_count_;
}

void ClientOutbox::replyTo(double db_time) {
  if (open_start_ == kNoOpen) open();
  // The placeholder NULL was encoded when the packet opened; overwrite it with the stamped
  // one (same size, every string empty).
  std::string stamped;
  wire::appendMessage(stamped, nullMessage(db_time));
  std::memcpy(buf_.data() + open_start_ + wire::kPacketHeaderSize, stamped.data(), stamped.size());
  close();
}

void ClientOutbox::takeReady(OutboundBatch& out) {
  if (!led_by_null_) close();
  const size_t ready = open_start_ == kNoOpen ? buf_.size() : open_start_;
  if (ready == 0) return;
  if (ready == buf_.size() && out.empty()) {
    out.bytes.swap(buf_);
    out.pieces.swap(shared_);
    buf_.clear();
    shared_.clear();
    shared_bytes_ = 0;
    return;
  }
  // A piece at offset `ready` ends a message of the ready part: the open packet's first
  // bytes are its header.
  const size_t base = out.bytes.size();
  out.bytes.append(buf_, 0, ready);
  size_t moved = 0;
  while (moved < shared_.size() && shared_[moved].at <= ready) {
    shared_bytes_ -= shared_[moved].data->size();
    out.pieces.push_back({base + shared_[moved].at, std::move(shared_[moved].data)});
    ++moved;
  }
  shared_.erase(shared_.begin(), shared_.begin() + static_cast<std::ptrdiff_t>(moved));
  for (SharedPiece& p : shared_) p.at -= ready;
  buf_.erase(0, ready);
  if (open_start_ != kNoOpen) open_start_ -= ready;
}

}  // namespace moos::db
