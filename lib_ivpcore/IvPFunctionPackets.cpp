#include "IvPFunctionPackets.h"

#include "NumberText.h"

namespace {

// The original's packet budget: the id and the part together fill 1950 characters.
constexpr size_t kPacketBudget = 1950;

}  // namespace

std::vector<std::string> IvPFunctionPackets(const std::string& encoded, const std::string& id) {
  const size_t part_size = id.size() < kPacketBudget ? kPacketBudget - id.size() : 1;
  const size_t count = encoded.size() / part_size + 1;
  const std::string head = "P," + id + "," + std::to_string(count) + ",";
  std::vector<std::string> packets;
  packets.reserve(count);
  for (size_t i = 0; i < count; ++i)
    packets.push_back(head + std::to_string(i + 1) + "," +
                      encoded.substr(i * part_size, part_size));
  return packets;
}

bool IvPFunctionPacketJoiner::add(const std::string& packet, std::string& id, std::string& encoded,
                                  std::string& error) {
  error.clear();
  // P , id , count , index , part: the part itself may hold any number of commas.
  size_t cut[4];
  size_t from = 0;
  for (size_t& c : cut) {
    c = packet.find(',', from);
    if (c == std::string::npos) {
      error = "not a BHV_IPF packet (expected 'P,<id>,<count>,<index>,<part>')";
      return false;
    }
    from = c + 1;
  }
  int count = 0, index = 0;
  if (packet.compare(0, cut[0], "P") != 0 ||
      !textToInt(packet.substr(cut[1] + 1, cut[2] - cut[1] - 1), count) ||
      !textToInt(packet.substr(cut[2] + 1, cut[3] - cut[2] - 1), index) || count < 1 || index < 1 ||
      index > count || cut[1] == cut[0] + 1) {
    error = "not a BHV_IPF packet (expected 'P,<id>,<count>,<index>,<part>')";
    return false;
  }
  const std::string packet_id = packet.substr(cut[0] + 1, cut[1] - cut[0] - 1);
  Pending& p = m_pending[packet_id];
  if (p.parts.size() != static_cast<size_t>(count)) {
    // A first packet, or one that disagrees with earlier ones about the count: start over.
    p.parts.assign(count, "");
    p.have.assign(count, false);
    p.missing = count;
  }
  if (!p.have[index - 1]) --p.missing;
  p.have[index - 1] = true;
  p.parts[index - 1] = packet.substr(cut[3] + 1);
  if (p.missing > 0) return false;
  id = packet_id;
  encoded.clear();
  for (const std::string& part : p.parts) encoded += part;
  m_pending.erase(packet_id);
  return true;
}
