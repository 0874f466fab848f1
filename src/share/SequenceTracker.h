// Per-sender sequence bookkeeping for received frames: each (sender, channel) stream keeps
// its highest sequence and a 64-frame window, so a repeat is recognised and dropped, a
// frame arriving late still counts, and a gap that is never filled counts as lost.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>

class SequenceTracker {
 public:
  enum class Verdict { Fresh, Late, Duplicate };

  Verdict accept(uint64_t sender, const std::string& channel, uint64_t sequence);

  uint64_t lost() const { return lost_; }  // gaps not (yet) filled
  uint64_t duplicates() const { return duplicates_; }
  uint64_t late() const { return late_; }
  size_t streams() const { return streams_.size(); }

 private:
  struct Window {
    uint64_t highest = 0;
    uint64_t seen = 0;  // bit i: highest - i has arrived
  };
  std::map<std::pair<uint64_t, std::string>, Window> streams_;
  uint64_t lost_ = 0;
  uint64_t duplicates_ = 0;
  uint64_t late_ = 0;
};
