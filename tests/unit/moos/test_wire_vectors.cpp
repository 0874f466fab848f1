// The codec against the real MOOSDB's bytes: every packet of every capture in
// ../shared/spec/moos-wire-vectors decodes to the annotated fields and re-encodes to the
// identical bytes.
#include <boost/test/unit_test.hpp>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "WireCodec.h"

namespace fs = std::filesystem;
using namespace moos::wire;

namespace {

struct Chunk {
  std::string file;
  int number = 0;
  std::string kind;
  std::string bytes;
  std::vector<std::string> annotations;
};

fs::path vectorDir() {
  const char* shared = std::getenv("MOOSIVP_SHARED");
  return fs::path(shared ? shared : "../shared") / "spec" / "moos-wire-vectors";
}

std::vector<Chunk> loadChunks() {
  std::vector<Chunk> chunks;
  for (const auto& entry : fs::directory_iterator(vectorDir())) {
    if (entry.path().extension() != ".hex") continue;
    std::ifstream in(entry.path());
    std::string line;
    Chunk* current = nullptr;
    while (std::getline(in, line)) {
      if (line.rfind("@ ", 0) == 0) {
        chunks.push_back({});
        current = &chunks.back();
        current->file = entry.path().filename().string();
        auto k = line.find("kind=");
        current->kind = line.substr(k + 5, line.find(' ', k) - k - 5);
        auto c = line.find("chunk=");
        current->number = std::atoi(line.c_str() + c + 6);
      } else if (current && !line.empty() && line[0] == '#') {
        current->annotations.push_back(line);
      } else if (current && !line.empty()) {
        if (!current->annotations.empty()) continue;  // bytes only before the decode
        std::istringstream hex(line);
        std::string byte;
        while (hex >> byte) current->bytes += static_cast<char>(std::stoi(byte, nullptr, 16));
      }
    }
  }
  return chunks;
}

std::string field(const std::string& line, const std::string& name) {
  auto p = line.find(" " + name + "=");
  if (p == std::string::npos) return "";
  p += name.size() + 2;
  if (line[p] == '"') {
    std::string out;
    for (size_t i = p + 1; i < line.size() && line[i] != '"'; ++i) {
      if (line[i] == '\\' && i + 1 < line.size()) {
        ++i;
        out += line[i] == 'n' ? '\n' : line[i];
      } else {
        out += line[i];
      }
    }
    return out;
  }
  return line.substr(p, line.find(' ', p) - p);
}

}  // namespace

BOOST_AUTO_TEST_CASE(every_captured_packet_round_trips_byte_exact) {
  auto chunks = loadChunks();
  BOOST_REQUIRE_GE(chunks.size(), 100u);
  size_t packets = 0, messages = 0;
  for (const Chunk& c : chunks) {
    BOOST_TEST_CONTEXT(c.file << " chunk " << c.number) {
      if (c.kind == "banner") continue;
      uint32_t total = 0;
      std::string why;
      BOOST_REQUIRE(framePacket(c.bytes, kDefaultMaxPacket, total, why) == FrameStatus::Complete);
      BOOST_REQUIRE_EQUAL(total, c.bytes.size());
      std::vector<CMOOSMsg> msgs;
      BOOST_REQUIRE_MESSAGE(decodePacket(c.bytes, msgs, why), why);
      BOOST_CHECK(encodePacket(msgs) == c.bytes);
      ++packets;
      messages += msgs.size();

      // Compare with the annotated decode: "#  msg[i] len id type dtype" then
      // "src srcaux community key", then times, then sval.
      size_t index = 0;
      for (size_t a = 0; a < c.annotations.size(); ++a) {
        const std::string& line = c.annotations[a];
        if (line.find("msg[") == std::string::npos) continue;
        BOOST_REQUIRE_LT(index, msgs.size());
        const CMOOSMsg& m = msgs[index++];
        BOOST_CHECK_EQUAL(std::to_string(m.m_nID), field(line, "id"));
        BOOST_CHECK_EQUAL(std::string(1, m.m_cMsgType), field(line, "type").substr(1, 1));
        BOOST_CHECK_EQUAL(std::string(1, m.m_cDataType), field(line, "dtype").substr(1, 1));
        const std::string& names = c.annotations[a + 1];
        BOOST_CHECK_EQUAL(m.m_sSrc, field(names, "src"));
        BOOST_CHECK_EQUAL(m.m_sOriginatingCommunity, field(names, "community"));
        BOOST_CHECK_EQUAL(m.m_sKey, field(names, "key"));
        const std::string& times = c.annotations[a + 2];
        BOOST_CHECK_CLOSE(m.m_dfTime, std::stod(field(times, "time")), 1e-12);
        BOOST_CHECK_CLOSE(m.m_dfVal, std::stod(field(times, "dval")), 1e-12);
      }
      BOOST_CHECK_EQUAL(index, msgs.size());
    }
  }
  BOOST_TEST_MESSAGE(packets << " packets, " << messages << " messages");
  BOOST_CHECK_GE(packets, 150u);
}
