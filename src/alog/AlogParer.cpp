#include "AlogParer.h"

#include <algorithm>
#include <iostream>

#include "AlogReader.h"
#include "MBUtils.h"
#include "NumberFormat.h"
#include "OutputBuffer.h"
#include "PlusProgress.h"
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

namespace {

void finishPass(std::ostream* progress, PlusProgress& pluses, const AlogReader& reader) {
  pluses.finish();
  // The original counts one line more than the file has (the read that meets the end).
  if (progress) *progress << withCommas(reader.lineNumber() + 1) << " lines total.\n";
}

}  // namespace

void AlogParer::findMarks(AlogReader& reader, std::ostream* progress) {
  PlusProgress pluses(progress ? *progress : std::cerr, progress != nullptr);
  AlogEntry entry;
  while (reader.nextEntry(entry)) {
    if (options_.mark_vars.matches(entry.var)) marks_.push_back(entry.timestamp);
    pluses.at(reader.lineNumber());
  }
  finishPass(progress, pluses, reader);
  std::sort(marks_.begin(), marks_.end());
  tally_.marks = marks_.size();
}

bool AlogParer::nearMark(double t) const {
  const double half = options_.window / 2;
  auto it = std::lower_bound(marks_.begin(), marks_.end(), t - half);
  return it != marks_.end() && *it <= t + half;
}

void AlogParer::pare(AlogReader& reader, OutputBuffer& out, std::ostream* progress) {
  PlusProgress pluses(progress ? *progress : std::cerr, progress != nullptr);
  AlogEntry entry;
  AlogLineKind kind;
  while (reader.next(entry, kind)) {
    pluses.at(reader.lineNumber());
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
  finishPass(progress, pluses, reader);
}
