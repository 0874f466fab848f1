// The MOOSDB's semantics without sockets (spec §4.2, §5-§7): admission of clients, the
// variable store with its type lock, subscriptions with intervals, wildcard filters,
// server requests, the DB_* variables, and the mail each client is owed, kept as wire
// bytes in its ClientOutbox. The server feeds it decoded packets and writes out what
// takeReady() returns; unit tests drive it directly with a fake clock.
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "DBClient.h"
#include "DBVariable.h"
#include "LockStepSchedule.h"
#include "LockStepSettings.h"
#include "MOOSMsg.h"
#include "ResponsePolicy.h"

namespace moos::db {

struct DBCoreOptions {
  std::string community = "#1";
  std::string hostname = "localhost";  // WELCOME source_aux "hostname=<host>"
  // Bytes a client may have queued and not yet handed to its socket; going over cuts it off.
  // One message is always accepted into an empty queue, so a single large message fits.
  size_t max_client_queue = 32u << 20;
  ResponsePolicy response;
  std::function<double()> clock;                // DB time (warped); default MOOSLocalTime
  std::function<void(const std::string&)> log;  // console lines; default: none
  // Lock-step (docs/lockstep.md): the DB is the clock; `clock` is not used. The waited-for
  // names include the ANTLER block's apps (the caller adds them).
  std::optional<LockStepSettings> lockstep;
};

class DBCore {
 public:
  explicit DBCore(DBCoreOptions options);
  ~DBCore();
  DBCore(const DBCore&) = delete;
  DBCore& operator=(const DBCore&) = delete;

  struct Admission {
    ClientId id = 0;            // 0 = refused
    std::string refusal;        // why, when refused
    std::string poison_packet;  // the POISON to send before closing, when refused
  };
  // Handles the handshake packet's messages (spec §4.2). On success the WELCOME is the first
  // thing in the new client's outbox and DB_EVENT connected=<name> has been posted.
  Admission admit(const std::vector<CMOOSMsg>& handshake);
  // Forgets a client: subscriptions, filters and mail; posts DB_EVENT disconnected=<name>.
  void disconnect(ClientId id);

  // Processes one packet from a client (spec §5, §6.2, §7).
  // The messages may be modified and their contents swapped out (values move into the store).
  void handlePacket(ClientId id, std::span<CMOOSMsg> messages);
  // The same at DB time `now`, so a server can read the clock once per batch of packets
  // (clock reads are a measurable share of per-message cost in a VM).
  void handlePacket(ClientId id, std::span<CMOOSMsg> messages, double now);
  // The periodic DB_TIME/DB_UPTIME/DB_CLIENTS/DB_VARSUMMARY/DB_QOS/DB_RWSUMMARY refresh.
  void publishStatus();

  // Clients that have bytes ready since the last call (each listed once).
  void takeDirty(std::vector<ClientId>& out);
  // Appends the client's complete packets to `out`: a gather list for the socket, or (for
  // tests) flattened into plain bytes.
  void takeReady(ClientId id, OutboundBatch& out);
  void takeReady(ClientId id, std::string& out);
  // Values at least this long are held once, by reference, however many subscribers get them.
  static constexpr size_t kShareValuesFrom = 64u << 10;
  // Makes `slot` an `n`-byte buffer (contents unspecified) for a value the server receives
  // straight from the socket, recycling the buffer of an earlier large value when it can.
  void prepareValueBuffer(std::string& slot, size_t n);
  // Clients that went over their queue bound since the last call, with the reason.
  void takeCutOff(std::vector<std::pair<ClientId, std::string>>& out);

  const DBClient* client(ClientId id) const;
  double now() const { return options_.clock(); }

  bool lockStep() const { return lockstep_ != nullptr; }
  // Lock-step housekeeping on the server's sweep timer (`real_now`: any real-seconds clock):
  // the start time-out and notes about a clock that waits for someone.
  void lockStepPoll(double real_now);

 private:
  double clockNow() const { return packet_time_ >= 0 ? packet_time_ : options_.clock(); }
  DBVariable& variable(const std::string& name);
  std::vector<DBVariable*> sortedVariables();
  std::vector<DBClient*> clientsNewestFirst() const;

  void notify(DBClient* from, CMOOSMsg& msg);
  void registerVar(DBClient& c, const std::string& name, double interval);
  void unregisterVar(DBClient& c, const std::string& name);
  void wildcardRegister(DBClient& c, const CMOOSMsg& msg);
  void wildcardUnregister(DBClient& c, const CMOOSMsg& msg);
  void serverRequest(DBClient& c, const CMOOSMsg& msg);
  void clearAll();
  void refreshFilterMatches(DBVariable& v, const std::string& writer);
  // Queues one copy of `msg` for `c`; `encoded` caches its encoding across subscribers.
  // With `shared` set, that is the value and msg's own is ignored.
  void deliver(DBClient& c, const CMOOSMsg& msg, std::string_view& encoded,
               const std::shared_ptr<const std::string>& shared);
  bool admitToQueue(DBClient& c, size_t bytes);
  void queueCurrentValue(DBClient& c, DBVariable& v, double now);
  void post(const std::string& key, const std::string& value);
  void post(const std::string& key, double value);
  void markDirty(DBClient& c);

  // Reports (DBReports.cpp).
  std::string clientsReport() const;
  std::string varSummaryReport();
  std::string qosReport() const;
  std::string rwSummaryReport();
  std::string procSummary(DBClient& c);
  std::vector<std::string> subscribedNames(const DBClient& c);

  // Lock-step (DBLockStep.cpp). The DB_* refresh runs every 2 s of lock-step time.
  static constexpr int64_t kStepStatusPeriodNs = 2'000'000'000;
  double stepTime() const;
  void lockStepDecide(DBClient& c, std::span<CMOOSMsg> messages);
  void lockStepNotify(DBClient& c, CMOOSMsg& msg);
  void lockStepControl(DBClient& c, const CMOOSMsg& msg);
  void lockStepAfterPacket(DBClient& c);
  void lockStepArrived(const std::string& name);
  void lockStepStart();
  void runRounds();
  void deliverPending();
  void grantTick(DBClient& c);
  std::vector<DBClient*> scheduledNewestFirst() const;

  std::shared_ptr<const std::string> shareValue(std::string& value);
  void recycleInto(std::string& value);

  // Buffers of shared values whose last reader is done, handed back to decoding so a
  // stream of large values does not allocate (and page-fault) a new buffer per message.
  struct ValuePool {
    std::vector<std::string> free;
  };
  std::shared_ptr<ValuePool> value_pool_ = std::make_shared<ValuePool>();

  DBCoreOptions options_;
  std::string db_name_;
  double start_time_;
  double packet_time_ = -1;  // the time of the packet being handled, -1 outside one
  ClientId next_id_ = 1;
  uint64_t filter_generation_ = 1;
  std::unordered_map<std::string, std::unique_ptr<DBVariable>> vars_;
  std::map<ClientId, std::unique_ptr<DBClient>> clients_;  // ascending id = connect order
  std::vector<ClientId> dirty_;
  std::vector<std::pair<ClientId, std::string>> cut_off_;

  // Lock-step state: the schedule, the participants' posts held until their round ends
  // (then applied in sender-name order), and the poll's bookkeeping.
  struct PendingPost {
    ClientId from;
    std::string sender;
    CMOOSMsg msg;
  };
  std::unique_ptr<LockStepSchedule> lockstep_;
  std::vector<PendingPost> pending_;
  bool in_rounds_ = false;
  bool halt_noted_ = false;
  double poll_first_ = -1;   // real time of the first poll
  double wait_noted_ = -1;   // real time of the last note about a waiting clock
  int64_t wait_round_ = -1;  // the round that note was about
  double wait_since_ = -1;   // real time that round was first seen waiting
};

}  // namespace moos::db
