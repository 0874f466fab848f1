// The MOOSDB as the lock-step clock (docs/lockstep.md): who takes part, rounds of ticks, the
// participants' posts held until their round is over and then applied in sender-name order,
// so that what every client sees, and in which order, does not depend on thread timing.
#include <algorithm>
#include <cmath>

#include "DBCore.h"
#include "LockStepProtocol.h"
#include "MBUtils.h"

namespace moos::db {
namespace {

// Periods in whole nanoseconds, between a millisecond and a day (a client's AppTick of 0,
// "as fast as possible", arrives as its own choice of period).
int64_t periodNs(double seconds) {
  return static_cast<int64_t>(std::llround(std::clamp(seconds, 1e-3, 86400.0) * 1e9));
}

std::string namesText(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

double DBCore::stepTime() const {
  return options_.lockstep->start + static_cast<double>(lockstep_->now()) * 1e-9;
}

// A client's first packet after the welcome says what it is: ours send LOCKSTEP_JOIN in it
// (the join itself is handled with the packet's other messages), anything else is passive.
void DBCore::lockStepDecide(DBClient& c, std::span<CMOOSMsg> messages) {
  for (const CMOOSMsg& m : messages) {
    if (m.m_cMsgType == MOOS_NOTIFY && m.m_sKey == lockstep::kJoinVar) {
      c.step_role = DBClient::StepRole::Participant;
      return;
    }
  }
  c.step_role = DBClient::StepRole::Passive;
}

void DBCore::lockStepNotify(DBClient& c, CMOOSMsg& msg) {
  if (lockstep::isLockStepVar(msg.m_sKey)) {
    lockStepControl(c, msg);
    return;
  }
  const bool participant = c.step_role == DBClient::StepRole::Participant;
  // After the clock has stopped the run is over: what participants post on their way out
  // would land in logs at random, so it is dropped.
  if (participant && lockstep_->halted()) return;
  // Posts made outside the sender's own tick (a passive client's, a participant's before its
  // first tick) carry the community's time, not whatever clock the sender had.
  if (!participant || !lockstep_->isTicking(c.id)) msg.m_dfTime = clockNow();
  // A passive client's post is applied at once; a participant's when its round is over
  // (runRounds), with all the others of that round.
  if (!participant) {
    notify(&c, msg);
    return;
  }
  pending_.push_back({c.id, c.name, std::move(msg)});
}

// After each packet: an arrival may start the clock, an answer may end the round. Done here
// rather than message by message, so that the rest of a packet (the posts after a join, say)
// is handled before the clock moves.
void DBCore::lockStepAfterPacket(DBClient& c) {
  if (!lockstep_->started() && c.step_role != DBClient::StepRole::Undecided)
    lockStepArrived(c.name);
  runRounds();
}

void DBCore::lockStepControl(DBClient& c, const CMOOSMsg& msg) {
  if (msg.m_sKey == lockstep::kJoinVar) {
    double period = msg.m_dfVal;
    if (!msg.IsDouble()) setDoubleOnString(period, msg.m_sVal);
    c.step_role = DBClient::StepRole::Participant;
    c.hold_mail = !lockstep_->halted();
    lockstep_->join(c.id, c.name, periodNs(period));
  } else if (msg.m_sKey == lockstep::kDoneVar) {
    const lockstep::Done done = lockstep::parseDone(msg.m_sVal);
    if (done.period > 0) lockstep_->setPeriod(c.id, periodNs(done.period));
    if (done.leave) {
      lockstep_->leave(c.id, done.halt);
      c.hold_mail = false;  // no tick will push it any more
    }
    lockstep_->done(c.id);
  }
}

void DBCore::lockStepArrived(const std::string& name) {
  if (lockstep_->started()) return;
  lockstep_->arrived(name);
  if (lockstep_->missing().empty()) lockStepStart();
}

void DBCore::lockStepStart() {
  if (lockstep_->started()) return;
  options_.log("lock-step: the clock starts at " + doubleToString(stepTime(), 3));
  lockstep_->start();
  runRounds();
}

void DBCore::runRounds() {
  if (in_rounds_ || !lockstep_->started()) return;
  in_rounds_ = true;
  while (!lockstep_->roundInProgress()) {
    deliverPending();
    std::optional<LockStepSchedule::Round> r = lockstep_->next();
    if (!r) break;
    packet_time_ = -1;  // the clock may have moved: stamps read it afresh
    for (const LockStepSchedule::Member& m : r->left) post("DB_EVENT", "disconnected=" + m.name);
    if (r->idle) {
      if (lockstep_->halted() && !halt_noted_) {
        halt_noted_ = true;
        // No tick will push the participants' mail any more.
        for (auto& [id, client] : clients_) {
          client->hold_mail = false;
          markDirty(*client);
        }
        options_.log("lock-step: the clock halted at " + doubleToString(stepTime(), 3) +
                     " (a client leaving said the run is over)");
      }
      break;
    }
    for (const LockStepSchedule::Member& m : r->joined) post("DB_EVENT", "connected=" + m.name);
    if (r->status) publishStatus();
    for (LockStepSchedule::Id id : r->due) {
      auto it = clients_.find(id);
      if (it == clients_.end())
        lockstep_->done(id);
      else
        grantTick(*it->second);
    }
  }
  in_rounds_ = false;
}

void DBCore::deliverPending() {
  if (pending_.empty()) return;
  std::vector<PendingPost> batch = std::move(pending_);
  pending_.clear();
  // Arrival order mixes senders by thread timing; each sender's own order is kept.
  std::stable_sort(batch.begin(), batch.end(),
                   [](const PendingPost& a, const PendingPost& b) { return a.sender < b.sender; });
  for (PendingPost& p : batch) {
    auto it = clients_.find(p.from);
    notify(it == clients_.end() ? nullptr : it->second.get(), p.msg);
  }
}

void DBCore::grantTick(DBClient& c) {
  const double t = stepTime();
  CMOOSMsg tick = CMOOSMsg(MOOS_NOTIFY, lockstep::kTickVar, t, t);
  tick.m_sSrc = db_name_;
  tick.m_sOriginatingCommunity = options_.community;
  c.outbox.add(tick);
  markDirty(c);
}

std::vector<DBClient*> DBCore::scheduledNewestFirst() const {
  std::vector<DBClient*> out;
  for (LockStepSchedule::Id id : lockstep_->scheduledNewestFirst()) {
    auto it = clients_.find(id);
    if (it != clients_.end()) out.push_back(it->second.get());
  }
  return out;
}

void DBCore::lockStepPoll(double real_now) {
  if (!lockstep_) return;
  if (poll_first_ < 0) poll_first_ = real_now;
  const double waited = real_now - poll_first_;
  if (!lockstep_->started()) {
    const std::string missing = namesText(lockstep_->missing());
    if (waited >= options_.lockstep->start_timeout) {
      options_.log("lock-step: starting without " + missing + ": not connected after " +
                   doubleToStringX(options_.lockstep->start_timeout, 2) +
                   " s (the ANTLER block's apps and LockStepWaitFor are awaited)");
      lockStepStart();
    } else if (waited >= 2 && real_now - wait_noted_ >= 5) {
      options_.log("lock-step: waiting for " + missing + " before starting the clock");
      wait_noted_ = real_now;
    }
    return;
  }
  if (!lockstep_->roundInProgress()) return;
  if (wait_round_ != lockstep_->now()) {
    wait_round_ = lockstep_->now();
    wait_since_ = real_now;
  } else if (real_now - wait_since_ >= 10 && real_now - wait_noted_ >= 10) {
    options_.log("lock-step: the clock has waited " + doubleToString(real_now - wait_since_, 0) +
                 " s at " + doubleToString(stepTime(), 3) + " for " +
                 namesText(lockstep_->waitingFor()));
    wait_noted_ = real_now;
  }
}

}  // namespace moos::db
