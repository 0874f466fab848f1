// What the DB core's tests read back: wire bytes an outbox produced, decoded packet by
// packet, and the mail a client is owed, taken from the core and decoded.
#pragma once

#include <boost/test/unit_test.hpp>
#include <string>
#include <vector>

#include "DBCore.h"
#include "WireCodec.h"

inline std::vector<std::vector<CMOOSMsg>> decodedPackets(const std::string& bytes) {
  std::vector<std::vector<CMOOSMsg>> out;
  std::string_view rest(bytes);
  while (!rest.empty()) {
    uint32_t total = 0;
    std::string why;
    BOOST_REQUIRE(moos::wire::framePacket(rest, 1u << 30, total, why) ==
                  moos::wire::FrameStatus::Complete);
    out.emplace_back();
    BOOST_REQUIRE_MESSAGE(moos::wire::decodePacket(rest.substr(0, total), out.back(), why), why);
    rest.remove_prefix(total);
  }
  return out;
}

// Every message the client is owed, packet boundaries dropped.
inline std::vector<CMOOSMsg> takeMail(moos::db::DBCore& db, moos::db::ClientId id) {
  std::vector<moos::db::ClientId> dirty;
  db.takeDirty(dirty);
  std::string bytes;
  db.takeReady(id, bytes);
  std::vector<CMOOSMsg> out;
  for (auto& packet : decodedPackets(bytes)) out.insert(out.end(), packet.begin(), packet.end());
  return out;
}
