// The asynchronous (V10) client of a MOOSDB over TCP (spec §4.1, §6.1, §6.3, §8.2, §9).
// One comms thread runs the connection: banner and handshake, a TIMING heartbeat at the front
// of a packet at least every second, the whole outbox written as one packet, pushed mail read
// into a bounded inbox, skew estimation, and reconnection after the DB goes away (or is not
// up yet): the first retry after 50 ms, the delay doubling up to ~1 s. Unlike the reference client
// it keeps its subscriptions across a reconnect and re-sends them itself, and it never drops mail:
// a full inbox pauses reading (TCP back- pressure) and a full outbox makes Post wait while
// connected.
#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include "MOOSComms.h"

struct MOOSClientOptions {
  std::string host = "localhost";
  int port = 9000;
  std::string name;  // the client name sent in the handshake
  // Real seconds between connection attempts: the first retry after a failed attempt waits
  // reconnect_initial_s, each further one twice as long, up to reconnect_interval_s. An app
  // started just before its MOOSDB listens thus connects within ~50 ms, not a second later.
  // A welcome from the DB starts the sequence again.
  double reconnect_interval_s = 1.0;
  double reconnect_initial_s = 0.05;
  double handshake_timeout_s = 5.0;  // real seconds to wait for the welcome
  // Skew correction against the DB clock; switched off by itself when the DB runs on this
  // host (the welcome's skew then only measures the DB's pre-handshake pause).
  bool skew_correction = true;
  size_t max_outbox_bytes = 64u << 20;
  size_t max_inbox_bytes = 64u << 20;
  // Largest packet accepted from the DB, and the limit for one posted message (larger
  // posts are refused: Notify returns false).
  size_t max_packet_bytes = 64u << 20;
  bool quiet = false;  // no connection messages on stderr
  // Lock-step (docs/lockstep.md): > 0 joins the clock of a DB whose welcome says it runs
  // lock-step, ticking every this many simulated seconds; 0 stays out (a passive client).
  double lockstep_period = 0;
};

class MOOSAsyncCommClient : public MOOSComms {
 public:
  MOOSAsyncCommClient();
  ~MOOSAsyncCommClient() override;  // closes (flushing up to 1 s) if still running
  MOOSAsyncCommClient(const MOOSAsyncCommClient&) = delete;
  MOOSAsyncCommClient& operator=(const MOOSAsyncCommClient&) = delete;

  // Starts the comms thread; it keeps trying to connect until Close(). Set the callbacks
  // before calling this. Returns false if already running or the options are unusable.
  bool Run(const MOOSClientOptions& options);
  // The original's spelling: Run(host, port, name).
  bool Run(const std::string& host, int port, const std::string& name);

  // Waits up to `timeout_s` real seconds for the outbox to be written to the socket.
  bool Flush(double timeout_s = 2.0);
  // Stops the comms thread. With flush, first waits up to 1 s for the outbox to drain.
  void Close(bool flush = true);

  // Waits up to `timeout_s` real seconds for the connection to be established.
  bool WaitUntilConnected(double timeout_s);

  // True after the DB refused the handshake (POISON, e.g. duplicate name); the client then
  // stops trying, as the reference does. The reason is in GetPoisonReason().
  bool IsPoisoned() const;
  std::string GetPoisonReason() const;
  // DB host name from the welcome's `hostname=` token.
  std::string GetDBHostName() const;
  // Messages dropped from a full outbox while disconnected (the only way mail is dropped).
  size_t GetDroppedOutboxCount() const;

  // MOOSComms
  bool Post(CMOOSMsg& msg) override;
  bool PostKeepingSource(CMOOSMsg& msg) override;
  bool Register(const std::string& var, double interval = 0) override;
  bool Register(const std::string& var_pattern, const std::string& app_pattern,
                double interval) override;
  bool UnRegister(const std::string& var) override;
  bool UnRegister(const std::string& var_pattern, const std::string& app_pattern) override;
  bool Fetch(MOOSMSG_LIST& mail) override;
  std::optional<size_t> ReadMailInline(double timeout_s) override;
  bool HasMail() const override;
  bool ServerRequest(const std::string& what, MOOSMSG_LIST& answers,
                     double timeout_s = 2.0) override;
  bool IsConnected() const override;
  LockStepLink GetLockStepLink() const override;
  std::string GetCommunityName() const override;
  std::string GetMOOSName() const override;

 private:
  class Impl;  // keeps Boost.Asio out of this header
  std::unique_ptr<Impl> impl_;
};

// The original library's names for the same client.
using CMOOSCommClient = MOOSAsyncCommClient;
