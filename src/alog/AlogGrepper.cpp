#include "AlogGrepper.h"

#include <unordered_set>

#include "AlogReader.h"
#include "MBUtils.h"
#include "OutputBuffer.h"
#include "StableTimeSort.h"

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

namespace {

bool isGapOrLenVar(std::string_view var) { return var.ends_with("_GAP") || var.ends_with("_LEN"); }

// The value of `key` in "KEY1=v1,KEY2=v2": the original compares the pattern with each
// field's key in lower case, so only a lower-case pattern finds anything.
bool subField(std::string_view value, std::string_view key, std::string_view& field) {
  while (!value.empty()) {
    const size_t comma = value.find(',');
    std::string_view part = value.substr(0, comma);
    value = comma == std::string_view::npos ? std::string_view() : value.substr(comma + 1);
    const size_t eq = part.find('=');
    if (eq == std::string_view::npos) continue;
    std::string_view k = part.substr(0, eq);
    while (!k.empty() && k.front() == ' ') k.remove_prefix(1);
    while (!k.empty() && k.back() == ' ') k.remove_suffix(1);
    if (k.size() != key.size()) continue;
    bool same = true;
    for (size_t i = 0; i < k.size() && same; ++i) {
      const char c = k[i] >= 'A' && k[i] <= 'Z' ? static_cast<char>(k[i] - 'A' + 'a') : k[i];
      same = c == key[i];
    }
    if (!same) continue;
    field = part.substr(eq + 1);
    while (!field.empty() && field.front() == ' ') field.remove_prefix(1);
    while (!field.empty() && field.back() == ' ') field.remove_suffix(1);
    return true;
  }
  return false;
}

}  // namespace

bool AlogGrepper::matches(const AlogEntry& entry) const {
  if (!options_.gap_lines && isGapOrLenVar(entry.var)) return false;
  return options_.patterns.matchesEntry(entry.var, entry.src);
}

void AlogGrepper::renderColumns(const AlogEntry& entry, std::string& text) const {
  text.clear();
  const std::string_view raw = trimmedValue(entry);
  std::string value;
  if (!options_.subpattern.empty()) {
    for (const std::string& key : options_.subpattern) {
      std::string_view field;
      if (!subField(raw, key, field)) continue;
      if (!value.empty())
        value += options_.keep_keys ? std::string(", ") : std::string(1, options_.separator);
      if (options_.keep_keys) value.append(key).push_back('=');
      value.append(field);
    }
  }
  // No field found (or none asked for): the whole value.
  if (value.empty()) value.assign(raw);
  // A format ending in the source prints the source alone ("time:var:src", as the
  // original's output shows); any other prints each named column.
  if (options_.columns.back() == GrepColumn::Src) {
    text.assign(entry.src);
    return;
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
}

void AlogGrepper::runSorted(AlogReader& first, AlogReader& second, OutputBuffer& out) {
  double latest = 0;
  bool any = false;
  StableTimeSortHooks hooks;
  hooks.select = [&](const AlogEntry& entry, std::string& text) {
    if (!matches(entry)) {
      tally_.drop(entry.line.size());
      return false;
    }
    // Out-of-order entries are counted before duplicates go: that is what sorting fixed.
    if (any && entry.timestamp < latest) ++tally_.resorts;
    if (!any || entry.timestamp > latest) latest = entry.timestamp;
    any = true;
    if (options_.columns.empty()) {
      text.assign(entry.line);
    } else {
      renderColumns(entry, text);
    }
    return true;
  };
  hooks.restart = [&] {
    tally_ = FilterTally{};
    any = false;
  };
  // A duplicate is a line identical to one written before; identical lines have equal times,
  // so the lines of the current time are all that needs remembering. The original also drops
  // a header line repeated (the closing banner).
  std::unordered_set<std::string> header_seen, same_time;
  double same_time_value = 0;
  hooks.header = [&](std::string_view line) {
    if (!options_.columns.empty()) return;
    if (options_.count_comments) tally_.drop(line.size());
    if (options_.remove_duplicates && !header_seen.emplace(line).second) return;
    if (options_.header) out.writeLine(line);
  };
  hooks.emit = [&](double time, std::string_view line) {
    if (!options_.columns.empty()) {
      out.writeLine(line);
      return;
    }
    if (options_.remove_duplicates) {
      if (same_time.empty() || time != same_time_value) {
        same_time.clear();
        same_time_value = time;
      }
      if (!same_time.emplace(line).second) return;
    }
    AlogEntry entry;
    parseAlogLine(line, entry);
    tally_.keep(entry.var, line.size());
    out.writeLine(line);
  };
  stableTimeSort(first, second, hooks);
}

void AlogGrepper::run(AlogReader& reader, OutputBuffer& out, AlogReader* second_pass) {
  const bool data_mode = !options_.columns.empty();
  if (options_.sort && second_pass && options_.pick == GrepPick::All) {
    runSorted(reader, *second_pass, out);
    return;
  }
  const bool header = options_.header && !data_mode && options_.pick == GrepPick::All;
  std::string text, final_text, previous_time;
  bool have_final = false, have_previous = false;
  AlogEntry entry;
  AlogLineKind kind;
  while (reader.next(entry, kind)) {
    if (kind == AlogLineKind::Comment) {
      if (header) out.writeLine(entry.line);
      if (options_.count_comments) tally_.drop(entry.line.size());
      continue;
    }
    if (kind == AlogLineKind::Malformed && options_.keep_bad) out.writeLine(entry.line);
    if (kind != AlogLineKind::Entry) continue;
    if (!matches(entry)) {
      tally_.drop(entry.line.size());
      continue;
    }
    if (data_mode) {
      // Data for plotting has one value per time: the original drops an entry stamped with
      // the same time as the matching entry before it (a re-sent copy, or a second variable
      // posted in the same instant).
      const bool repeat = have_previous && previous_time == entry.time;
      previous_time.assign(entry.time);
      have_previous = true;
      if (repeat) continue;
      renderColumns(entry, text);
    } else {
      text.assign(entry.line);
    }
    tally_.keep(entry.var, entry.line.size());
    if (options_.pick == GrepPick::First) {
      out.writeLine(text);
      return;
    }
    if (options_.pick == GrepPick::Final) {
      final_text = text;
      have_final = true;
    } else {
      out.writeLine(text);
    }
  }
  if (have_final) out.writeLine(final_text);
}
