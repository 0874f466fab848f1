#include "SequenceTracker.h"

SequenceTracker::Verdict SequenceTracker::accept(uint64_t sender, const std::string& channel,
                                                 uint64_t sequence) {
  auto [it, is_new] = streams_.try_emplace({sender, channel});
  Window& w = it->second;
  // A stream is joined where it is: frames sent before this receiver listened are not lost.
  if (is_new) {
    w.highest = sequence;
    w.seen = 1;
    return Verdict::Fresh;
  }
  if (sequence > w.highest) {
    const uint64_t shift = sequence - w.highest;
    lost_ += shift - 1;
    w.seen = shift >= 64 ? 1 : (w.seen << shift) | 1;
    w.highest = sequence;
    return Verdict::Fresh;
  }
  const uint64_t back = w.highest - sequence;
  if (back >= 64 || (w.seen >> back) & 1) {
    ++duplicates_;  // a repeat, or too old to tell: dropped either way
    return Verdict::Duplicate;
  }
  w.seen |= uint64_t{1} << back;
  if (lost_ > 0) --lost_;
  ++late_;
  return Verdict::Late;
}
