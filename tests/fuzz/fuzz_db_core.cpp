// libFuzzer target for the DB's semantics: the input is a stream of packets from one client
// (framed and decoded as the server does); the core must never crash, and everything it
// queues for its clients must be well-formed packets.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "DBCore.h"
#include "PacketDecoder.h"
#include "WireCodec.h"

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

void checkPackets(std::string_view bytes) {
  while (!bytes.empty()) {
    uint32_t total = 0;
    std::string why;
    check(moos::wire::framePacket(bytes, 1u << 30, total, why) ==
          moos::wire::FrameStatus::Complete);
    std::vector<CMOOSMsg> msgs;
    check(moos::wire::decodePacket(bytes.substr(0, total), msgs, why));
    bytes.remove_prefix(total);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  double clock = 1000;
  moos::db::DBCoreOptions o;
  o.max_client_queue = 1u << 16;
  o.clock = [&clock] { return clock; };
  moos::db::DBCore db(std::move(o));
  // Two clients: the fuzzer speaks for an asynchronous one (odd first byte) or a synchronous
  // one, and a watcher subscribed to everything receives the consequences.
  const bool async = size > 0 && (data[0] & 1);
  auto a = db.admit({CMOOSMsg(MOOS_DATA, async ? "asynchronous" : "", std::string("fz"), 0.0)});
  auto w = db.admit({CMOOSMsg(MOOS_DATA, "asynchronous", std::string("watch"), 0.0)});
  CMOOSMsg all(MOOS_WILDCARD_REGISTER, "watch", std::string("AppPattern=*,VarPattern=*"), 0.0);
  std::vector<CMOOSMsg> reg{all};
  db.handlePacket(w.id, reg);

  std::string_view in(reinterpret_cast<const char*>(data), size);
  if (!in.empty()) in.remove_prefix(1);
  moos::db::PacketDecoder decoder;
  while (!in.empty()) {
    uint32_t total = 0;
    std::string why;
    if (moos::wire::framePacket(in, 1u << 20, total, why) != moos::wire::FrameStatus::Complete)
      break;
    if (!decoder.decode(in.substr(0, total), why)) break;
    in.remove_prefix(total);
    db.handlePacket(a.id, decoder.messages());
    clock += 0.3;
    if (static_cast<int>(clock * 10) % 7 == 0) db.publishStatus();
  }
  std::vector<moos::db::ClientId> dirty;
  db.takeDirty(dirty);
  for (auto id : {a.id, w.id}) {
    std::string out;
    db.takeReady(id, out);
    checkPackets(out);
  }
  return 0;
}
