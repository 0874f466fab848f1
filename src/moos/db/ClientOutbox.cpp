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

}  // namespace

void ClientOutbox::open() {
  open_start_ = buf_.size();
  open_count_ = 0;
  buf_.resize(buf_.size() + wire::kPacketHeaderSize);
  if (led_by_null_) {
    wire::appendMessage(buf_, nullMessage(-1));
    ++open_count_;
  }
}

void ClientOutbox::close() {
  if (open_start_ == kNoOpen) return;
  char* header = buf_.data() + open_start_;
  putInt32(header, static_cast<int32_t>(buf_.size() - open_start_));
  putInt32(header + 4, open_count_);
  header[8] = 0;
  open_start_ = kNoOpen;
  open_count_ = 0;
}

void ClientOutbox::addEncoded(std::string_view message) {
  if (open_start_ != kNoOpen && !led_by_null_ &&
      buf_.size() - open_start_ + message.size() > kPacketSoftLimit)
    close();
  if (open_start_ == kNoOpen) open();
  buf_.append(message);
  ++open_count_;
}

std::string_view ClientOutbox::add(const CMOOSMsg& message) {
  if (open_start_ != kNoOpen && !led_by_null_ &&
      buf_.size() - open_start_ + message.GetSizeInBytesWhenSerialised() > kPacketSoftLimit)
    close();
  if (open_start_ == kNoOpen) open();
  const size_t at = buf_.size();
  if (message.m_sVal.size() < kLargePayload) {
    wire::appendMessage(buf_, message);
  } else {
    // The codec sizes its output with resize(), which zero-fills: for a large payload that
    // is a second pass over it. Encode the message with an empty value instead, then patch
    // the two lengths that change (msg_len first, the value's length prefix last, spec §3.3)
    // and append the payload with a plain copy.
    CMOOSMsg head;
    head.m_nID = message.m_nID;
    head.m_cMsgType = message.m_cMsgType;
    head.m_cDataType = message.m_cDataType;
    head.m_sSrc = message.m_sSrc;
    head.m_sSrcAux = message.m_sSrcAux;
    head.m_sOriginatingCommunity = message.m_sOriginatingCommunity;
    head.m_sKey = message.m_sKey;
    head.m_dfTime = message.m_dfTime;
    head.m_dfVal = message.m_dfVal;
    head.m_dfVal2 = message.m_dfVal2;
    wire::appendMessage(buf_, head);
    const size_t n = message.m_sVal.size();
    putInt32(buf_.data() + at, static_cast<int32_t>(buf_.size() - at + n));
    putInt32(buf_.data() + buf_.size() - 4, static_cast<int32_t>(n));
    buf_.append(message.m_sVal);
  }
  ++open_count_;
  return std::string_view(buf_).substr(at);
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
  std::memcpy(buf_.data() + open_start_ + wire::kPacketHeaderSize, stamped.data(),
              stamped.size());
  close();
}

bool ClientOutbox::hasReady() const {
  if (led_by_null_) return open_start_ == kNoOpen ? !buf_.empty() : open_start_ > 0;
  return !buf_.empty();
}

void ClientOutbox::takeReady(std::string& out) {
  if (!led_by_null_) close();
  const size_t ready = open_start_ == kNoOpen ? buf_.size() : open_start_;
  if (ready == 0) return;
  if (ready == buf_.size() && out.empty()) {
    out.swap(buf_);
    buf_.clear();
  } else {
    out.append(buf_, 0, ready);
    buf_.erase(0, ready);
    if (open_start_ != kNoOpen) open_start_ -= ready;
  }
}

}  // namespace moos::db
