// BHV_IPF packets: how a function's text travels in MOOS posts, as the original helm sends
// it. Every post is "P,<id>,<count>,<index>,<part>", the parts joined in index order (1 to
// count) giving the IvPFunctionToString() text. The id is "<behavior>^<helm iteration>".
#pragma once

#include <map>
#include <string>
#include <vector>

// Cuts `encoded` into packets of at most 1950 - id.size() characters of function text each,
// the original's size: a text of that length or more takes length / size + 1 packets (so a
// text that fills its packets exactly is followed by one with an empty part).
std::vector<std::string> IvPFunctionPackets(const std::string& encoded, const std::string& id);

// Collects packets until a function's text is complete. Packets of several functions may
// arrive interleaved; a packet repeated before its function completes replaces the earlier
// copy.
class IvPFunctionPacketJoiner {
 public:
  // Returns true when this packet completes a function: `id` and `encoded` are then set.
  // A malformed packet returns false with `error` set; otherwise `error` is cleared.
  bool add(const std::string& packet, std::string& id, std::string& encoded, std::string& error);
  // Functions still waiting for packets.
  size_t pending() const { return m_pending.size(); }

 private:
  struct Pending {
    std::vector<std::string> parts;
    std::vector<bool> have;
    size_t missing = 0;
  };
  std::map<std::string, Pending> m_pending;
};
