#include "ShareFrame.h"

#include "WireCodec.h"

namespace {

constexpr std::string_view kMagic = "PSH1";

void putU64(std::string& out, uint64_t v) {
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

uint64_t getU64(std::string_view in) {
  uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(in[i]);
  return v;
}

}  // namespace

void startShareFrame(std::string& out, uint64_t sender, uint64_t sequence) {
  out.append(kMagic);
  putU64(out, sender);
  putU64(out, sequence);
}

void appendShareMessage(std::string& out, const CMOOSMsg& msg) {
  moos::wire::appendMessage(out, msg);
}

std::string encodeShareFrame(uint64_t sender, uint64_t sequence, const CMOOSMsg& msg) {
  std::string out;
  out.reserve(kShareFrameHeader + msg.GetSizeInBytesWhenSerialised());
  startShareFrame(out, sender, sequence);
  appendShareMessage(out, msg);
  return out;
}

std::optional<ShareFrame> decodeShareFrame(std::string_view bytes, std::string& why) {
  if (bytes.size() < kShareFrameHeader || bytes.substr(0, 4) != kMagic) {
    why = "not a pShare frame";
    return std::nullopt;
  }
  ShareFrame f;
  f.sender = getU64(bytes.substr(4, 8));
  f.sequence = getU64(bytes.substr(12, 8));
  std::string_view rest = bytes.substr(kShareFrameHeader);
  if (rest.empty()) {
    why = "a frame without a message";
    return std::nullopt;
  }
  while (!rest.empty()) {
    CMOOSMsg m;
    if (!moos::wire::decodeMessage(rest, m, why)) return std::nullopt;
    f.msgs.push_back(std::move(m));
  }
  return f;
}
