#include "AlogClipper.h"

#include <ostream>
#include <string_view>

#include "AlogReader.h"
#include "NumberFormat.h"
#include "OutputBuffer.h"

namespace {
// The helm's decision domain is posted once at start-up, yet every BHV_IPF in the window
// needs it to be read: the original keeps it whatever its time.
constexpr std::string_view kAlwaysKept = "IVPHELM_DOMAIN";
}  // namespace

void AlogClipper::run(AlogReader& reader, OutputBuffer& out) {
  AlogEntry entry;
  AlogLineKind kind;
  while (reader.next(entry, kind)) {
    if (kind == AlogLineKind::Comment) {
      out.writeLine(entry.line);
      continue;
    }
    if (kind != AlogLineKind::Entry) continue;
    ++tally_.lines;
    tally_.chars += entry.line.size();
    if (window_.contains(entry.timestamp) || entry.var == kAlwaysKept) {
      out.writeLine(entry.line);
    } else if (window_.before(entry.timestamp)) {
      ++tally_.front_lines;
      tally_.front_chars += entry.line.size();
    } else {
      ++tally_.back_lines;
      tally_.back_chars += entry.line.size();
    }
  }
}

void printClipReport(std::ostream& os, const std::string& in_file, const ClipTally& t) {
  const uint64_t lines = t.front_lines + t.back_lines;
  const uint64_t chars = t.front_chars + t.back_chars;
  os << "\nProcessing input file " << in_file << "...\n\n";
  os << "Total lines clipped:    " << withCommas(lines) << " (" << percentOf(lines, t.lines)
     << " pct)\n";
  os << "Front lines clipped:    " << withCommas(t.front_lines) << "\n";
  os << "Back lines clipped:    " << withCommas(t.back_lines) << "\n";
  os << "Total chars clipped: " << withCommas(chars) << " (" << percentOf(chars, t.chars)
     << " pct)\n";
  os << "Front chars clipped: " << withCommas(t.front_chars) << "\n";
  os << "Back chars clipped: " << withCommas(t.back_chars) << "\n\n";
}
