#include "AlogRemover.h"

#include "AlogReader.h"
#include "OutputBuffer.h"

bool AlogRemover::removes(const AlogEntry& entry) const {
  if (options_.patterns.matchesEntry(entry.var, entry.src)) return true;
  if (options_.strings || options_.numbers) {
    const bool number = hasNumericValue(entry);
    if (number ? options_.numbers : options_.strings) return true;
  }
  return false;
}

void AlogRemover::run(AlogReader& reader, OutputBuffer& out) {
  AlogEntry entry;
  AlogLineKind kind;
  while (reader.next(entry, kind)) {
    if (kind == AlogLineKind::Entry && !hasNegativeTime(entry) &&
        !(options_.clean && !hasValueColumn(entry))) {
      if (removes(entry)) {
        tally_.drop(entry.line.size());
      } else {
        tally_.keep(entry.var, entry.line.size());
        out.writeLine(entry.line);
      }
      continue;
    }
    // Everything else the original passes through as a plain line (the header, an entry
    // before the log's start); --clean removes all but the header.
    const bool unusable = kind != AlogLineKind::Comment && kind != AlogLineKind::Blank;
    if (options_.clean && unusable) {
      tally_.drop(entry.line.size());
    } else {
      tally_.keepLine(entry.line.size());
      out.writeLine(entry.line);
    }
  }
}
