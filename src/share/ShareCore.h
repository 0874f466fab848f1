// pShare without the MOOS app around it: the output and input tables, the frames and their
// sequence numbers, and a transport. The app hands it configuration and the mail of its
// subscriptions; the core sends what is due, and passes what arrives (after the input's
// white list, echo suppression and duplicate dropping) to the importer, which posts it
// into the local MOOSDB under its original source.
//
// Threads: configuration and share() run on the app's thread; receive() runs on the
// transport's thread and calls the importer there. One mutex guards the tables; sends and
// imports happen outside it.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "InputTable.h"
#include "LocalAddresses.h"
#include "OutputTable.h"
#include "SequenceTracker.h"
#include "ShareChannel.h"
#include "ShareTransport.h"

// The largest serialised message pShare forwards, as the original (48 KiB).
inline constexpr size_t kMaxShareMessageBytes = 49152;
// Frames carry several messages up to this size: one Ethernet payload where the route
// leaves the machine (a lost IP fragment would lose the whole frame), nearly a whole UDP
// datagram on loopback and over the tcpq hub. A larger message travels alone.
inline constexpr size_t kNetworkFrameBytes = 1400;
inline constexpr size_t kLocalFrameBytes = 60000;

struct ShareCoreOptions {
  TransportSettings transport;
  // Is this dotted IPv4 address one of this machine's? Default: LocalAddresses.
  std::function<bool(const std::string& ip)> is_local;
};

struct ShareStats {
  uint64_t sent = 0;             // messages sent (in frames)
  uint64_t frames_sent = 0;      // frames published
  uint64_t send_errors = 0;      // publishes the transport refused
  uint64_t too_big = 0;          // messages over 48 KiB, not forwarded
  uint64_t frames_received = 0;  // frames that arrived for one of our inputs
  uint64_t received = 0;         // messages in them
  uint64_t imported = 0;         // posted into the local MOOSDB
  uint64_t white_listed = 0;     // dropped by an input's white list
  uint64_t echoes = 0;           // dropped: we share that name outwards ourselves
  uint64_t duplicates = 0;       // dropped: the same frame again
  uint64_t lost = 0;             // sequence gaps never filled
  uint64_t late = 0;             // arrived out of order, still imported
  uint64_t bad_frames = 0;       // could not be decoded
  uint64_t not_ours = 0;         // a point frame naming another host, or no input listening
};

class ShareCore {
 public:
  using Importer = std::function<void(CMOOSMsg& msg)>;

  ShareCore(ShareTransport& transport, ShareCoreOptions options, uint64_t sender_id,
            Importer importer);

  // Adds (or renews) an output; the effect says what to (re)subscribe.
  OutputTable::Effect addOutput(const ShareSpec& spec, double now);
  // Starts listening; "" or why not (a second listener on that port, a transport error).
  std::string addInput(const InputSpec& spec);

  // Notifications from the local MOOSDB: each goes out on every route that is due, those for
  // one channel together in as few frames as fit. `notes` gets the original's terminal
  // lines (new wildcard routes, oversize messages).
  void share(const MOOSMSG_LIST& mail, double now, std::vector<std::string>& notes);
  void share(const CMOOSMsg& msg, double now, std::vector<std::string>& notes);
  // A frame from the transport, on `channel`.
  void receive(const std::string& channel, std::string_view bytes);

  std::string outputSummary() const;
  std::string inputSummary() const;
  std::string routingTable() const;  // "ROUTING INFORMATION" as printed on each change
  ShareStats stats() const;
  size_t outputCount() const;
  size_t inputCount() const;
  std::vector<std::string> takeErrors();  // transport errors since the last call
  uint64_t senderId() const { return sender_; }

 private:
  ShareTransport& transport_;
  ShareCoreOptions options_;
  uint64_t sender_;
  Importer importer_;
  LocalAddresses local_;

  mutable std::mutex mutex_;
  OutputTable outputs_;
  InputTable inputs_;
  SequenceTracker tracker_;
  std::map<std::string, uint64_t> next_sequence_;  // by channel
  ShareStats stats_;
  std::vector<std::string> errors_;
};
