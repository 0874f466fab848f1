#include "AlogRemover.h"

#include "AlogReader.h"
#include "OutputBuffer.h"

bool AlogRemover::removes(const AlogEntry& entry) const {
  if (options_.patterns.matchesEntry(entry.var, entry.src)) return true;
  if (options_.clean && trimmedValue(entry).empty()) return true;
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
    if (kind == AlogLineKind::Comment) {
      out.writeLine(entry.line);
    } else if (kind == AlogLineKind::Malformed) {
      // Without --clean such a line is damage the reader has already recorded.
      if (options_.clean) ++cleaned_;
    } else if (kind == AlogLineKind::Entry) {
      if (removes(entry)) {
        tally_.drop(entry);
      } else {
        tally_.keep(entry);
        out.writeLine(entry.line);
      }
    }
  }
}
