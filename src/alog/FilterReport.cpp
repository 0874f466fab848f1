#include "FilterReport.h"

#include <ostream>

#include "NumberFormat.h"

void FilterTally::keep(const AlogEntry& entry) {
  ++lines_kept;
  chars_kept += entry.line.size();
  // std::set::emplace allocates only for a name not seen yet.
  if (kept_vars.find(entry.var) == kept_vars.end()) kept_vars.emplace(entry.var);
}

void FilterTally::drop(const AlogEntry& entry) {
  ++lines_dropped;
  chars_dropped += entry.line.size();
}

void printFilterReport(std::ostream& os, const FilterTally& t, bool show_resorts) {
  const uint64_t lines = t.lines_kept + t.lines_dropped;
  const uint64_t chars = t.chars_kept + t.chars_dropped;
  if (show_resorts) os << "        Total re-sorts: " << t.resorts << "\n";
  os << "  Total lines retained: " << t.lines_kept << " (" << percentOf(t.lines_kept, lines)
     << "%)\n";
  os << "  Total lines excluded: " << t.lines_dropped << " (" << percentOf(t.lines_dropped, lines)
     << "%)\n";
  os << "  Total chars retained: " << t.chars_kept << " (" << percentOf(t.chars_kept, chars)
     << "%)\n";
  os << "  Total chars excluded: " << t.chars_dropped << " (" << percentOf(t.chars_dropped, chars)
     << "%)\n";
  os << "    Variables retained: (" << t.kept_vars.size() << ")";
  const char* sep = " ";
  for (const auto& v : t.kept_vars) {
    os << sep << v;
    sep = ", ";
  }
  os << "\n";
}
