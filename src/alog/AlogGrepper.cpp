#include "AlogGrepper.h"

#include <algorithm>
#include <ostream>
#include <unordered_map>

#include "AlogReader.h"
#include "MBUtils.h"
#include "OutputBuffer.h"

namespace {

struct KeptLine {
  double time;
  std::string text;
};

}  // namespace

bool parseGrepColumns(const std::string& spec, std::vector<GrepColumn>& columns) {
  columns.clear();
  for (const std::string& raw : parseString(spec, ':')) {
    const std::string word = tolower(stripBlankEnds(raw));
    if (word == "time" || word == "t") {
      columns.push_back(GrepColumn::Time);
    } else if (word == "var" || word == "variable") {
      columns.push_back(GrepColumn::Var);
    } else if (word == "src" || word == "source") {
      columns.push_back(GrepColumn::Src);
    } else if (word == "val" || word == "value" || word == "v") {
      columns.push_back(GrepColumn::Val);
    } else {
      return false;
    }
  }
  return !columns.empty();
}

bool AlogGrepper::render(const AlogEntry& entry, std::string& text) const {
  text.clear();
  if (options_.columns.empty()) {
    text.assign(entry.line);
    return true;
  }
  std::string value(trimmedValue(entry));
  if (!options_.subpattern.empty()) {
    std::string field;
    if (!tokParse(value, options_.subpattern, ',', '=', field)) return false;
    value = stripBlankEnds(field);
  }
  for (size_t i = 0; i < options_.columns.size(); ++i) {
    if (i > 0) text.push_back(options_.separator);
    switch (options_.columns[i]) {
      case GrepColumn::Time:
        text.append(entry.time);
        break;
      case GrepColumn::Var:
        text.append(entry.var);
        break;
      case GrepColumn::Src:
        text.append(entry.src);
        break;
      case GrepColumn::Val:
        text.append(value);
        break;
    }
  }
  return true;
}

void AlogGrepper::run(AlogReader& reader, OutputBuffer& out) {
  const bool copy_header = options_.columns.empty() && options_.pick == GrepPick::All;
  const bool buffered = options_.sort;
  std::vector<KeptLine> kept;
  // The duplicates pLogger writes are the MOOSDB re-sending a variable's latest value, so
  // comparing with each variable's last kept line finds them in memory per variable.
  std::unordered_map<std::string, std::string> last_by_var;
  std::string var_key;
  std::string text;
  std::string final_text;
  bool have_final = false;
  double latest = 0;
  bool any_kept = false;

  AlogEntry entry;
  AlogLineKind kind;
  while (reader.next(entry, kind)) {
    if (kind == AlogLineKind::Comment) {
      if (copy_header) out.writeLine(entry.line);
      continue;
    }
    if (kind != AlogLineKind::Entry) continue;
    if (!options_.patterns.matchesEntry(entry.var, entry.src)) {
      tally_.drop(entry);
      continue;
    }
    if (!render(entry, text)) continue;
    // Out-of-order entries are counted before duplicates go: that is what sorting fixed.
    if (options_.sort) {
      if (any_kept && entry.timestamp < latest) ++tally_.resorts;
      if (!any_kept || entry.timestamp > latest) latest = entry.timestamp;
    }
    any_kept = true;
    if (options_.remove_duplicates) {
      var_key.assign(entry.var);
      std::string& last = last_by_var[var_key];
      if (last == entry.line) continue;
      last.assign(entry.line);
    }
    tally_.keep(entry);

    if (options_.pick == GrepPick::First) {
      out.writeLine(text);
      return;
    }
    if (options_.pick == GrepPick::Final) {
      final_text = text;
      have_final = true;
    } else if (buffered) {
      kept.push_back({entry.timestamp, text});
    } else {
      out.writeLine(text);
    }
  }
  if (have_final) out.writeLine(final_text);
  if (buffered) {
    std::stable_sort(kept.begin(), kept.end(),
                     [](const KeptLine& a, const KeptLine& b) { return a.time < b.time; });
    for (const auto& k : kept) out.writeLine(k.text);
  }
}
