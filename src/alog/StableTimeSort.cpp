#include "StableTimeSort.h"

#include <algorithm>
#include <queue>
#include <vector>

#include "AlogReader.h"

namespace {

struct Pending {
  double time;
  uint64_t order;  // file order breaks ties, so the sort is stable
  std::string text;
};

// Orders the cache's min-heap: earliest time first, file order among equal times.
struct Later {
  bool operator()(const Pending& a, const Pending& b) const {
    return a.time != b.time ? a.time > b.time : a.order > b.order;
  }
};

// Streams the selected entries through the cache and hands each one to `leave` as it leaves,
// with whether it left too late (older than one already out). Both passes run exactly this,
// so they agree on which entries are late. Header lines go to `header`.
template <typename Header, typename Leave>
void replayCache(AlogReader& reader, size_t capacity, const StableTimeSortHooks& hooks,
                 Header header, Leave leave) {
  std::priority_queue<Pending, std::vector<Pending>, Later> cache;
  bool emitted = false;
  double last = 0;
  auto pop = [&] {
    // Only the text is moved out; the time and order the heap compares stay intact.
    Pending p = std::move(const_cast<Pending&>(cache.top()));
    cache.pop();
    const bool late = emitted && p.time < last;
    if (!late) {
      last = p.time;
      emitted = true;
    }
    leave(std::move(p), late);
  };
  AlogEntry entry;
  AlogLineKind kind;
  uint64_t order = 0;
  bool any_entry = false;
  std::string text;
  while (reader.next(entry, kind)) {
    if (kind == AlogLineKind::Comment && !any_entry) header(entry.line);
    if (kind != AlogLineKind::Entry) continue;
    any_entry = true;
    if (!hooks.select(entry, text)) continue;
    cache.push({entry.timestamp, ++order, text});
    if (cache.size() > capacity) pop();
  }
  while (!cache.empty()) pop();
}

}  // namespace

void stableTimeSort(AlogReader& first, AlogReader& second, const StableTimeSortHooks& hooks,
                    size_t cache_size) {
  // Pass 1 finds the late entries and keeps them, in time order.
  std::vector<Pending> late;
  replayCache(
      first, cache_size, hooks, [](std::string_view) {},
      [&](Pending&& p, bool is_late) {
        if (is_late) late.push_back(std::move(p));
      });
  std::stable_sort(late.begin(), late.end(),
                   [](const Pending& a, const Pending& b) { return a.time < b.time; });

  // Pass 2 hands over the in-time entries, merging the late ones in at their places.
  if (hooks.restart) hooks.restart();
  size_t next_late = 0;
  replayCache(second, cache_size, hooks, hooks.header, [&](Pending&& p, bool is_late) {
    if (is_late) return;
    while (next_late < late.size() && late[next_late].time < p.time) {
      hooks.emit(late[next_late].time, late[next_late].text);
      ++next_late;
    }
    hooks.emit(p.time, p.text);
  });
  for (; next_late < late.size(); ++next_late)
    hooks.emit(late[next_late].time, late[next_late].text);
}
