// The lock-step clock of one MOOSDB (docs/lockstep.md), without sockets or messages: who
// takes part, when each is due, which tick is in progress, and when the clock may move on.
// Time is kept in whole nanoseconds after the start, so that apps whose periods divide one
// another tick at exactly the same instants.
//
// The clock runs in rounds. A round at time t grants a tick to every participant due at t;
// when all of them have answered (done) or gone, the owner delivers what they posted and asks
// for the next round, which jumps to the earliest due time. Joins and leaves take effect at
// round boundaries, in name order, so that they too happen at the same point on every run.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

class LockStepSchedule {
 public:
  using Id = uint64_t;

  // `wait_for`: the names the clock waits for before its first round (start()).
  // `status_period_ns`: how often rounds ask for the DB's status report.
  LockStepSchedule(std::vector<std::string> wait_for, int64_t status_period_ns);

  // Before the start: a client of this name has connected and said whether it takes part.
  void arrived(const std::string& name);
  // The awaited names that have not arrived, sorted.
  std::vector<std::string> missing() const;
  bool started() const { return started_; }
  void start() { started_ = true; }

  // A participant; it enters the schedule at the next round boundary: at the first round if
  // the clock has not run yet, else at the first multiple of its period after now.
  void join(Id id, const std::string& name, int64_t period_ns);
  // A new period from now on (the next due time is the first multiple after now).
  void setPeriod(Id id, int64_t period_ns);
  // Its tick is over.
  void done(Id id);
  // It leaves at the end of this round (with halt: the clock stops there too).
  void leave(Id id, bool halt);
  // It is gone now (disconnected); a tick it owed counts as done. Returns whether it had
  // been in the schedule (so its departure is announced).
  bool remove(Id id);

  bool halted() const { return halted_; }
  bool roundInProgress() const { return ticking_ > 0; }
  bool isParticipant(Id id) const;  // joined, scheduled or not yet
  bool isScheduled(Id id) const;    // in the schedule (visible to others)
  bool isTicking(Id id) const;      // owes the round in progress its answer

  struct Member {
    Id id;
    std::string name;
  };
  struct Round {
    int64_t t = 0;
    bool status = false;         // the DB's status report is due at t (before the ticks)
    std::vector<Member> left;    // left the schedule at the boundary, name order
    std::vector<Member> joined;  // entered it, name order
    std::vector<Id> due;         // granted a tick at t, name order
    bool idle = false;           // the clock stands: halted, or nobody scheduled
  };
  // Only when no round is in progress and the clock has started: the next round (which may
  // grant no tick: a status-only round, or an idle one). Advances now().
  std::optional<Round> next();

  int64_t now() const { return now_; }
  // Names of the participants the round in progress waits for, sorted.
  std::vector<std::string> waitingFor() const;
  // The scheduled participants, most recently joined first (the DB's DB_CLIENTS order).
  std::vector<Id> scheduledNewestFirst() const;

 private:
  struct Participant {
    Id id;
    std::string name;
    int64_t period = 0;
    int64_t due = 0;
    uint64_t rank = 0;  // join order
    bool scheduled = false;
    bool ticking = false;
    bool leaving = false;
  };
  Participant* find(Id id);
  const Participant* find(Id id) const;
  int64_t firstDueAfterNow(int64_t period) const;

  std::vector<std::string> wait_for_;
  std::vector<std::string> arrived_;
  int64_t status_period_;
  int64_t next_status_;
  std::vector<Participant> members_;  // kept sorted by name
  int64_t now_ = 0;
  uint64_t next_rank_ = 0;
  int ticking_ = 0;
  bool started_ = false;
  bool ran_ = false;  // a round has been granted
  bool halt_requested_ = false;
  bool halted_ = false;
};
