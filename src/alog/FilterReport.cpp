#include "FilterReport.h"

#include <ostream>

#include "NumberFormat.h"

void FilterTally::keep(std::string_view var, size_t chars) {
  keepLine(chars);
  // std::set::emplace allocates only for a name not seen yet.
  if (kept_vars.find(var) == kept_vars.end()) kept_vars.emplace(var);
}

void FilterTally::keepLine(size_t chars) {
  ++lines_kept;
  chars_kept += chars;
}

void FilterTally::drop(size_t chars) {
  ++lines_dropped;
  chars_dropped += chars;
}

void printFilterReport(std::ostream& os, const FilterTally& t, bool show_resorts,
                       DroppedWord dropped) {
  const uint64_t lines = t.lines_kept + t.lines_dropped;
  const uint64_t chars = t.chars_kept + t.chars_dropped;
  // The labels are right-aligned on their colon: "excluded" and "deleted" differ by one.
  const std::string_view lines_gone =
      dropped == DroppedWord::Excluded ? "  Total lines excluded: " : "   Total lines deleted: ";
  const std::string_view chars_gone =
      dropped == DroppedWord::Excluded ? "  Total chars excluded: " : "   Total chars deleted: ";
  if (show_resorts) os << "  Total re-sorts: " << t.resorts << "\n";
  os << "  Total lines retained: " << t.lines_kept << " (" << percentOf(t.lines_kept, lines)
     << "%)\n";
  os << lines_gone << t.lines_dropped << " (" << percentOf(t.lines_dropped, lines) << "%)\n";
  os << "  Total chars retained: " << t.chars_kept << " (" << percentOf(t.chars_kept, chars)
     << "%)\n";
  os << chars_gone << t.chars_dropped << " (" << percentOf(t.chars_dropped, chars) << "%)\n";
  os << "    Variables retained: (" << t.kept_vars.size() << ") ";
  const char* sep = "";
  for (const auto& v : t.kept_vars) {
    os << sep << v;
    sep = ", ";
  }
  os << "\n";
}
