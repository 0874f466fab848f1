#include "AlogCatenator.h"

#include <algorithm>
#include <ostream>

#include "AlogReader.h"
#include "MBUtils.h"
#include "OutputBuffer.h"

namespace {

std::string damageText(const AlogReader& reader) {
  return reader.path() + ": damaged or truncated input, first bad line " +
         std::to_string(reader.firstBadLine());
}

}  // namespace

bool AlogCatenator::precheck(const std::vector<std::string>& files, std::string& error) {
  spans_.clear();
  for (const auto& path : files) {
    AlogReader reader;
    if (!reader.open(path)) {
      error = reader.error();
      return false;
    }
    AlogSpan span;
    span.path = path;
    AlogEntry entry;
    while (reader.nextEntry(entry)) {
      // Postings that predate the session (negative times) are dropped when joining.
      if (entry.timestamp < 0) continue;
      span.first = span.has_entries ? std::min(span.first, entry.timestamp) : entry.timestamp;
      span.last = span.has_entries ? std::max(span.last, entry.timestamp) : entry.timestamp;
      span.has_entries = true;
    }
    if (reader.firstBadLine() != 0 || reader.readFailed()) {
      error = reader.readFailed() ? reader.error() : damageText(reader);
      return false;
    }
    if (!reader.logStart()) {
      error = path + ": no LOGSTART line in the header";
      return false;
    }
    span.log_start = *reader.logStart();
    spans_.push_back(span);
  }
  // Chronological: by each session's first entry on the common clock (LOGSTART alone ties
  // for logs cut from one session).
  auto start = [](const AlogSpan& s) { return s.log_start + (s.has_entries ? s.first : 0); };
  std::stable_sort(spans_.begin(), spans_.end(),
                   [&](const AlogSpan& a, const AlogSpan& b) { return start(a) < start(b); });
  for (size_t i = 1; i < spans_.size(); ++i) {
    const AlogSpan& a = spans_[i - 1];
    const AlogSpan& b = spans_[i];
    if (a.has_entries && b.has_entries && b.log_start + b.first < a.log_start + a.last) {
      error = "the sessions in " + a.path + " and " + b.path + " overlap in time";
      return false;
    }
  }
  return true;
}

bool AlogCatenator::write(OutputBuffer& out, std::ostream* progress, std::string& error) const {
  if (spans_.empty()) return true;
  const double base = spans_.front().log_start;
  for (size_t i = 0; i < spans_.size(); ++i) {
    const AlogSpan& span = spans_[i];
    if (progress) *progress << "Processing file: " << span.path << "\n";
    AlogReader reader;
    if (!reader.open(span.path)) {
      error = reader.error();
      return false;
    }
    const double shift = span.log_start - base;
    AlogEntry entry;
    AlogLineKind kind;
    while (reader.next(entry, kind)) {
      if (kind == AlogLineKind::Comment) {
        if (i == 0) out.writeLine(entry.line);
        continue;
      }
      if (kind != AlogLineKind::Entry) continue;
      if (i == 0) {
        out.writeLine(entry.line);
        continue;
      }
      if (entry.timestamp < 0) continue;
      // The original writes the shifted time with 3 decimals in place of the time text and
      // keeps the rest of the line, its column padding included, exactly as logged.
      std::string& buf = out.pending();
      buf.append(doubleToString(entry.timestamp + shift, 3));
      buf.append(entry.line.substr(
          static_cast<size_t>(entry.time.data() + entry.time.size() - entry.line.data())));
      buf.push_back('\n');
      out.maybeFlush();
    }
  }
  return out.ok();
}
