#include "AlogParer.h"

#include <algorithm>

#include "AlogReader.h"
#include "MBUtils.h"
#include "OutputBuffer.h"
#include "WildcardMatch.h"

void WildcardList::addList(const std::string& comma_list) {
  for (const std::string& p : parseString(comma_list, ',')) {
    const std::string name = stripBlankEnds(p);
    if (!name.empty()) patterns_.push_back(name);
  }
}

bool WildcardList::matches(std::string_view name) const {
  return std::any_of(patterns_.begin(), patterns_.end(),
                     [&](const std::string& p) { return wildcardMatch(p, name); });
}

void AlogParer::findMarks(AlogReader& reader) {
  AlogEntry entry;
  while (reader.nextEntry(entry)) {
    if (options_.mark_vars.matches(entry.var)) marks_.push_back(entry.timestamp);
  }
  std::sort(marks_.begin(), marks_.end());
  tally_.marks = marks_.size();
}

bool AlogParer::nearMark(double t) const {
  const double half = options_.window / 2;
  auto it = std::lower_bound(marks_.begin(), marks_.end(), t - half);
  return it != marks_.end() && *it <= t + half;
}

void AlogParer::pare(AlogReader& reader, OutputBuffer& out) {
  AlogEntry entry;
  AlogLineKind kind;
  while (reader.next(entry, kind)) {
    if (kind == AlogLineKind::Comment) {
      out.writeLine(entry.line);
      continue;
    }
    if (kind != AlogLineKind::Entry) continue;
    ++tally_.lines;
    if (options_.hit_vars.matches(entry.var)) {
      ++tally_.hit;
    } else if (options_.pare_vars.matches(entry.var) && !nearMark(entry.timestamp)) {
      ++tally_.pared;
    } else {
      out.writeLine(entry.line);
    }
  }
}
