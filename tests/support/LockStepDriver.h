// A lock-step participant over the wire, for tests (docs/lockstep.md): it joins a lock-step
// MOOSDB's clock with its own period, so a test decides when the community's time moves on
// (nothing moves while it holds a tick), and it sees the mail the DB sent before each tick.
//
//   LockStepDriver d(db.port(), "driver", 1.0, {"PONG"});
//   auto t = d.nextTick(5);           // the first tick (once the clock starts)
//   d.post("PING", 1);                // posted in this tick
//   d.done();                         // the clock may move on
//   d.nextTick(5);  d.mail()          // everything that came before the next tick
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "MOOSMsg.h"
#include "WireTestClient.h"

namespace moos::test {

class LockStepDriver {
 public:
  // Connects and joins in its first packet, registering `vars` in the same packet.
  LockStepDriver(int port, const std::string& name, double period,
                 const std::vector<std::string>& vars);

  // Reads until the DB grants the next tick (nothing after `timeout_s` real seconds); the
  // mail that came before it is appended to mail().
  std::optional<double> nextTick(double timeout_s);
  void post(const std::string& key, double value);
  void post(const std::string& key, const std::string& value);
  // Answers the tick; `extra` as in LOCKSTEP_DONE (",leave", ",leave,halt").
  void done(const std::string& extra = "");
  // Ticks, answering each, until a message on `var` has come or `max_ticks` have passed.
  std::optional<CMOOSMsg> runUntil(const std::string& var, int max_ticks, double timeout_s = 10);

  const std::vector<CMOOSMsg>& mail() const { return mail_; }
  std::vector<CMOOSMsg> mailOn(const std::string& var) const;
  double now() const { return now_; }
  WireTestClient& client() { return client_; }

 private:
  WireTestClient client_;
  double period_;
  double now_ = 0;
  std::vector<CMOOSMsg> mail_;
  std::vector<CMOOSMsg> carry_;  // read after a tick: the next tick's
};

}  // namespace moos::test
