// Versions for what a scene holds, so a viewer sends a client only what changed since the
// version it last sent it: every change of an item takes the next version, and every removal
// is logged with its version. The removal log is bounded; a client older than its oldest
// entry is sent the whole scene again.
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <utility>
#include <vector>

class ChangeLog {
 public:
  static constexpr size_t kMaxRemovals = 20000;

  uint64_t tick() { return ++version_; }
  uint64_t current() const { return version_; }
  void removed(const std::string& id);
  // Ids removed after `version`; false if the log no longer reaches back that far.
  bool removedSince(uint64_t version, std::vector<std::string>& ids) const;

 private:
  uint64_t version_ = 0;
  uint64_t forgotten_ = 0;  // versions up to this one have lost their removal entries
  std::deque<std::pair<uint64_t, std::string>> removals_;
};
