#include "ChangeLog.h"

void ChangeLog::removed(const std::string& id) {
  removals_.emplace_back(tick(), id);
  if (removals_.size() > kMaxRemovals) {
    forgotten_ = removals_.front().first;
    removals_.pop_front();
  }
}

bool ChangeLog::removedSince(uint64_t version, std::vector<std::string>& ids) const {
  if (version < forgotten_) return false;
  for (auto it = removals_.rbegin(); it != removals_.rend() && it->first > version; ++it)
    ids.push_back(it->second);
  return true;
}
