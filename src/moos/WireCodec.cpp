#include "WireCodec.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cstring>

namespace moos::wire {
namespace {

static_assert(std::endian::native == std::endian::little || std::endian::native == std::endian::big);

template <class T>
T toLittle(T v) {
  if constexpr (std::endian::native == std::endian::big) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    for (size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    std::memcpy(&v, b, sizeof(T));
  }
  return v;
}

template <class T>
void put(char*& p, T v) {
  v = toLittle(v);
  std::memcpy(p, &v, sizeof(T));
  p += sizeof(T);
}

void putString(char*& p, const std::string& s) {
  put<int32_t>(p, static_cast<int32_t>(s.size()));
  std::memcpy(p, s.data(), s.size());
  p += s.size();
}

// A bounded reader over one message: every read checks what is left.
struct Reader {
  const char* p;
  const char* end;
  template <class T>
  bool get(T& v) {
    if (static_cast<size_t>(end - p) < sizeof(T)) return false;
    std::memcpy(&v, p, sizeof(T));
    v = toLittle(v);
    p += sizeof(T);
    return true;
  }
  bool getString(std::string& s) {
    int32_t n;
    if (!get(n) || n < 0 || static_cast<size_t>(end - p) < static_cast<size_t>(n)) return false;
    s.assign(p, static_cast<size_t>(n));
    p += n;
    return true;
  }
};

// Every field of a message after its length, up to (not including) the value string.
bool readFieldsBeforeValue(Reader& r, CMOOSMsg& m) {
  return r.get(m.m_nID) && r.get(m.m_cMsgType) && r.get(m.m_cDataType) &&
         r.getString(m.m_sSrc) && r.getString(m.m_sSrcAux) &&
         r.getString(m.m_sOriginatingCommunity) && r.getString(m.m_sKey) &&
         r.get(m.m_dfTime) && r.get(m.m_dfVal) && r.get(m.m_dfVal2);
}

}  // namespace

std::string banner() {
  std::string b(kBannerText);
  b.resize(kBannerSize, '\0');
  return b;
}

bool bannerAccepted(std::string_view received) {
  std::string_view text = received.substr(0, received.find('\0'));
  if (text.size() != kBannerText.size()) return false;
  for (size_t i = 0; i < text.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(text[i])) !=
        std::tolower(static_cast<unsigned char>(kBannerText[i])))
      return false;
  return true;
}

void appendMessage(std::string& out, const CMOOSMsg& m) {
  const size_t len = m.GetSizeInBytesWhenSerialised();
  const size_t at = out.size();
  out.resize(at + len);
  char* p = out.data() + at;
  put<int32_t>(p, static_cast<int32_t>(len));
  put<int32_t>(p, m.m_nID);
  *p++ = m.m_cMsgType;
  *p++ = m.m_cDataType;
  putString(p, m.m_sSrc);
  putString(p, m.m_sSrcAux);
  putString(p, m.m_sOriginatingCommunity);
  putString(p, m.m_sKey);
  put<double>(p, m.m_dfTime);
  put<double>(p, m.m_dfVal);
  put<double>(p, m.m_dfVal2);
  putString(p, m.m_sVal);
}

PacketWriter::PacketWriter(std::string& out) : out_(out), start_(out.size()) {
  out_.resize(start_ + kPacketHeaderSize);
}

void PacketWriter::add(const CMOOSMsg& msg) {
  appendMessage(out_, msg);
  ++count_;
}

void PacketWriter::finish() {
  char* p = out_.data() + start_;
  put<int32_t>(p, static_cast<int32_t>(out_.size() - start_));
  put<int32_t>(p, count_);
  *p = 0;  // compression: never used in V10
}

FrameStatus framePacket(std::string_view buffered, size_t max_packet, uint32_t& total_len,
                        std::string& why) {
  if (buffered.size() < 4) return FrameStatus::NeedMore;
  int32_t len;
  std::memcpy(&len, buffered.data(), 4);
  len = toLittle(len);
  if (len < static_cast<int32_t>(kPacketHeaderSize)) {
    why = "packet length " + std::to_string(len) + " is below the 9-byte minimum";
    return FrameStatus::Bad;
  }
  if (static_cast<size_t>(len) > max_packet) {
    why = "packet length " + std::to_string(len) + " exceeds the limit of " +
          std::to_string(max_packet) + " bytes";
    return FrameStatus::Bad;
  }
  total_len = static_cast<uint32_t>(len);
  return buffered.size() >= total_len ? FrameStatus::Complete : FrameStatus::NeedMore;
}

bool decodeMessage(std::string_view& in, CMOOSMsg& m, std::string& why) {
  Reader outer{in.data(), in.data() + in.size()};
  int32_t len;
  if (!outer.get(len)) {
    why = "message header truncated";
    return false;
  }
  if (len < static_cast<int32_t>(kMinMessageSize) || static_cast<size_t>(len) > in.size()) {
    why = "message length " + std::to_string(len) + " does not fit (" +
          std::to_string(in.size()) + " bytes left)";
    return false;
  }
  Reader r{outer.p, in.data() + len};
  if (!readFieldsBeforeValue(r, m) || !r.getString(m.m_sVal)) {
    why = "message fields overrun its length of " + std::to_string(len);
    return false;
  }
  // A reader advances by msg_len (spec §3.2), so trailing bytes inside a message are skipped.
  in.remove_prefix(static_cast<size_t>(len));
  return true;
}

bool frameSingleValue(std::string_view buffered, uint32_t total, CMOOSMsg& head,
                      size_t& value_at) {
  Reader r{buffered.data(), buffered.data() + std::min<size_t>(buffered.size(), total)};
  int32_t packet_len, count, msg_len, value_len;
  char compressed;
  if (!r.get(packet_len) || !r.get(count) || !r.get(compressed) || !r.get(msg_len)) return false;
  if (static_cast<uint32_t>(packet_len) != total || count != 1 || compressed != 0 ||
      msg_len < 0 || static_cast<size_t>(msg_len) != total - kPacketHeaderSize)
    return false;
  if (!readFieldsBeforeValue(r, head) || !r.get(value_len) || value_len < 0) return false;
  value_at = static_cast<size_t>(r.p - buffered.data());
  return value_at + static_cast<size_t>(value_len) == total;
}

bool decodePacket(std::string_view packet, std::vector<CMOOSMsg>& out, std::string& why) {
  Reader r{packet.data(), packet.data() + packet.size()};
  int32_t total, count;
  char compressed;
  if (!r.get(total) || !r.get(count) || !r.get(compressed)) {
    why = "packet header truncated";
    return false;
  }
  if (static_cast<size_t>(total) != packet.size() || total < 0) {
    why = "packet length field " + std::to_string(total) + " does not match " +
          std::to_string(packet.size()) + " bytes";
    return false;
  }
  if (compressed != 0) {
    why = "compressed packets are not supported";
    return false;
  }
  size_t body = packet.size() - kPacketHeaderSize;
  if (count < 0 || static_cast<size_t>(count) > body / kMinMessageSize) {
    why = "message count " + std::to_string(count) + " impossible for a " +
          std::to_string(packet.size()) + "-byte packet";
    return false;
  }
  std::string_view rest = packet.substr(kPacketHeaderSize);
  out.reserve(out.size() + static_cast<size_t>(count));
  for (int32_t i = 0; i < count; ++i) {
    CMOOSMsg m;
    if (!decodeMessage(rest, m, why)) {
      why = "message " + std::to_string(i) + ": " + why;
      return false;
    }
    out.push_back(std::move(m));
  }
  if (!rest.empty()) {
    why = std::to_string(rest.size()) + " bytes left over after " + std::to_string(count) +
          " messages";
    return false;
  }
  return true;
}

}  // namespace moos::wire
