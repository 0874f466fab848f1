#include "AlogSorter.h"

#include <ostream>

#include "AlogReader.h"
#include "OutputBuffer.h"

void AlogSorter::write(const Cached& entry, OutputBuffer& out) {
  if (run_.empty() || entry.time != run_time_) {
    run_.clear();
    run_time_ = entry.time;
  }
  if (!run_.insert(entry.line).second) {
    ++tally_.duplicates;
    return;
  }
  out.writeLine(entry.line);
}

void AlogSorter::sort(AlogReader& reader, OutputBuffer& out) {
  AlogEntry entry;
  AlogLineKind kind;
  while (reader.next(entry, kind)) {
    if (kind == AlogLineKind::Comment) {
      out.writeLine(entry.line);
      continue;
    }
    if (kind != AlogLineKind::Entry) continue;
    ++tally_.entries;
    // From the back: pLogger's lines are nearly in order, so the place is usually the end.
    auto at = cache_.end();
    while (at != cache_.begin() && std::prev(at)->time > entry.timestamp) --at;
    if (at != cache_.end()) ++tally_.resorts;
    cache_.insert(at, Cached{entry.timestamp, std::string(entry.line)});
    if (cache_.size() > options_.cache_size) {
      write(cache_.front(), out);
      cache_.pop_front();
    }
    out.maybeFlush();
  }
  for (const Cached& c : cache_) write(c, out);
  cache_.clear();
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
