#include "AlogSorter.h"

#include <algorithm>
#include <ostream>
#include <queue>
#include <string>
#include <vector>

#include "AlogReader.h"
#include "OutputBuffer.h"

namespace {

struct Pending {
  double time;
  uint64_t order;  // file order breaks ties, so the sort is stable
  std::string line;
};

// Orders the cache's min-heap: earliest time first, file order among equal times.
struct Later {
  bool operator()(const Pending& a, const Pending& b) const {
    return a.time != b.time ? a.time > b.time : a.order > b.order;
  }
};

}  // namespace

namespace {

// Streams the entries through the cache and hands each one to `leave` as it leaves, with
// whether it left too late (older than one already out). Both passes of the sort run
// exactly this, so they agree on which entries are late. Header lines go to `header`.
template <typename Header, typename Leave>
void replayCache(AlogReader& reader, size_t capacity, const SortRenderer& render, Header header,
                 Leave leave) {
  std::priority_queue<Pending, std::vector<Pending>, Later> cache;
  bool emitted = false;
  double last = 0;
  auto pop = [&] {
    // Only the line is moved out; the time and order the heap compares stay intact.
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
  std::string text;
  while (reader.next(entry, kind)) {
    if (kind == AlogLineKind::Comment && order == 0) header(entry.line);
    if (kind != AlogLineKind::Entry || !render(entry, text)) continue;
    cache.push({entry.timestamp, ++order, text});
    if (cache.size() > capacity) pop();
  }
  while (!cache.empty()) pop();
}

}  // namespace

void AlogSorter::sort(AlogReader& first, AlogReader& second, OutputBuffer& out) {
  SortHooks hooks;
  hooks.render = [](const AlogEntry& entry, std::string& text) {
    text.assign(entry.line);
    return true;
  };
  sort(first, second, out, hooks);
}

void AlogSorter::sort(AlogReader& first, AlogReader& second, OutputBuffer& out,
                      const SortHooks& hooks) {
  // Pass 1 finds the late entries and keeps them, in time order.
  std::vector<Pending> late;
  replayCache(
      first, options_.cache_size, hooks.render, [](std::string_view) {},
      [&](Pending&& p, bool is_late) {
        ++tally_.entries;
        if (is_late) late.push_back(std::move(p));
      });
  std::stable_sort(late.begin(), late.end(),
                   [](const Pending& a, const Pending& b) { return a.time < b.time; });
  tally_.held_aside = late.size();

  // Pass 2 writes the in-time entries, merging the late ones in at their places.
  if (hooks.restart) hooks.restart();
  size_t next_late = 0;
  replayCache(
      second, options_.cache_size, hooks.render,
      [&](std::string_view line) {
        if (hooks.copy_header) out.writeLine(line);
      },
      [&](Pending&& p, bool is_late) {
        if (is_late) return;
        while (next_late < late.size() && late[next_late].time < p.time) {
          out.writeLine(late[next_late++].line);
        }
        out.writeLine(p.line);
      });
  while (next_late < late.size()) out.writeLine(late[next_late++].line);
}

void AlogSorter::check(AlogReader& reader, std::ostream& os) {
  std::string previous_line;
  double previous = 0;
  bool have_previous = false;
  AlogEntry entry;
  while (reader.nextEntry(entry)) {
    ++tally_.entries;
    if (have_previous && entry.timestamp < previous) {
      ++tally_.out_of_order_pairs;
      os << "Out-of-order pair detected: \n  " << previous_line << "\n  " << entry.line << "\n";
    }
    previous = entry.timestamp;
    previous_line.assign(entry.line);
    have_previous = true;
  }
}
