#include "LockStepSchedule.h"

#include <algorithm>

LockStepSchedule::LockStepSchedule(std::vector<std::string> wait_for, int64_t status_period_ns)
    : wait_for_(std::move(wait_for)),
      status_period_(std::max<int64_t>(1, status_period_ns)),
      next_status_(status_period_) {
  std::sort(wait_for_.begin(), wait_for_.end());
  wait_for_.erase(std::unique(wait_for_.begin(), wait_for_.end()), wait_for_.end());
}

void LockStepSchedule::arrived(const std::string& name) {
  if (std::find(arrived_.begin(), arrived_.end(), name) == arrived_.end()) arrived_.push_back(name);
}

std::vector<std::string> LockStepSchedule::missing() const {
  std::vector<std::string> out;
  for (const std::string& name : wait_for_)
    if (std::find(arrived_.begin(), arrived_.end(), name) == arrived_.end()) out.push_back(name);
  return out;
}

LockStepSchedule::Participant* LockStepSchedule::find(Id id) {
  for (Participant& p : members_)
    if (p.id == id) return &p;
  return nullptr;
}

const LockStepSchedule::Participant* LockStepSchedule::find(Id id) const {
  for (const Participant& p : members_)
    if (p.id == id) return &p;
  return nullptr;
}

bool LockStepSchedule::isParticipant(Id id) const { return find(id) != nullptr; }

bool LockStepSchedule::isScheduled(Id id) const {
  const Participant* p = find(id);
  return p && p->scheduled;
}

bool LockStepSchedule::isTicking(Id id) const {
  const Participant* p = find(id);
  return p && p->ticking;
}

int64_t LockStepSchedule::firstDueAfterNow(int64_t period) const {
  return (now_ / period + 1) * period;
}

void LockStepSchedule::join(Id id, const std::string& name, int64_t period_ns) {
  period_ns = std::max<int64_t>(1, period_ns);
  if (find(id)) {
    setPeriod(id, period_ns);
    return;
  }
  Participant p;
  p.id = id;
  p.name = name;
  p.period = period_ns;
  auto at = std::lower_bound(members_.begin(), members_.end(), name,
                             [](const Participant& m, const std::string& n) { return m.name < n; });
  members_.insert(at, std::move(p));
}

void LockStepSchedule::setPeriod(Id id, int64_t period_ns) {
  Participant* p = find(id);
  period_ns = std::max<int64_t>(1, period_ns);
  if (!p || p->period == period_ns) return;
  p->period = period_ns;
  // A tick in progress has already been followed by its next due time; re-grid that one.
  if (p->scheduled) p->due = firstDueAfterNow(period_ns);
}

void LockStepSchedule::done(Id id) {
  Participant* p = find(id);
  if (!p || !p->ticking) return;
  p->ticking = false;
  --ticking_;
}

void LockStepSchedule::leave(Id id, bool halt) {
  Participant* p = find(id);
  if (!p) return;
  p->leaving = true;
  if (halt) halt_requested_ = true;
}

bool LockStepSchedule::remove(Id id) {
  Participant* p = find(id);
  if (!p) return false;
  if (p->ticking) {
    p->ticking = false;
    --ticking_;
  }
  // One that said it leaves goes at the round boundary, where its departure is announced
  // whenever its connection actually closes.
  if (p->leaving) return false;
  const bool was_scheduled = p->scheduled;
  members_.erase(members_.begin() + (p - members_.data()));
  return was_scheduled;
}

std::optional<LockStepSchedule::Round> LockStepSchedule::next() {
  if (!started_ || ticking_ > 0) return std::nullopt;
  Round r;
  r.t = now_;
  for (auto it = members_.begin(); it != members_.end();) {
    if (!it->leaving) {
      ++it;
      continue;
    }
    if (it->scheduled) r.left.push_back({it->id, it->name});
    it = members_.erase(it);
  }
  if (halt_requested_) halted_ = true;
  if (halted_) {
    r.idle = true;
    return r;
  }
  for (Participant& p : members_) {
    if (p.scheduled) continue;
    p.scheduled = true;
    p.rank = next_rank_++;
    p.due = ran_ ? firstDueAfterNow(p.period) : now_;
    r.joined.push_back({p.id, p.name});
  }
  int64_t t = -1;
  for (const Participant& p : members_)
    if (p.scheduled && (t < 0 || p.due < t)) t = p.due;
  if (t < 0) {
    r.idle = true;
    return r;
  }
  t = std::min(t, next_status_);
  now_ = r.t = t;
  if (t >= next_status_) {
    r.status = true;
    next_status_ += status_period_;
  }
  for (Participant& p : members_) {
    if (!p.scheduled || p.due != t) continue;
    p.ticking = true;
    ++ticking_;
    p.due += p.period;
    r.due.push_back(p.id);
  }
  if (!r.due.empty()) ran_ = true;
  return r;
}

std::vector<std::string> LockStepSchedule::waitingFor() const {
  std::vector<std::string> out;
  for (const Participant& p : members_)
    if (p.ticking) out.push_back(p.name);
  return out;
}

std::vector<LockStepSchedule::Id> LockStepSchedule::scheduledNewestFirst() const {
  std::vector<const Participant*> in;
  for (const Participant& p : members_)
    if (p.scheduled) in.push_back(&p);
  std::sort(in.begin(), in.end(),
            [](const Participant* a, const Participant* b) { return a->rank > b->rank; });
  std::vector<Id> out;
  for (const Participant* p : in) out.push_back(p->id);
  return out;
}
