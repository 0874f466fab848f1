#include "AlogGrepper.h"

#include <ostream>

#include "AlogReader.h"
#include "AlogSorter.h"
#include "MBUtils.h"
#include "OutputBuffer.h"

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

void AlogGrepper::restart() {
  tally_ = FilterTally{};
  last_by_var_.clear();
  latest_ = 0;
  any_kept_ = false;
}

bool AlogGrepper::select(const AlogEntry& entry, std::string& text) {
  if (!options_.patterns.matchesEntry(entry.var, entry.src)) {
    tally_.drop(entry);
    return false;
  }
  if (!render(entry, text)) return false;
  // Out-of-order entries are counted before duplicates go: that is what sorting fixed.
  if (options_.sort) {
    if (any_kept_ && entry.timestamp < latest_) ++tally_.resorts;
    if (!any_kept_ || entry.timestamp > latest_) latest_ = entry.timestamp;
  }
  any_kept_ = true;
  if (options_.remove_duplicates) {
    var_key_.assign(entry.var);
    std::string& last = last_by_var_[var_key_];
    if (last == entry.line) return false;
    last.assign(entry.line);
  }
  tally_.keep(entry);
  return true;
}

void AlogGrepper::run(AlogReader& reader, OutputBuffer& out, AlogReader* second_pass) {
  const bool copy_header = options_.columns.empty() && options_.pick == GrepPick::All;
  if (options_.sort && second_pass && options_.pick == GrepPick::All) {
    SortHooks hooks;
    hooks.render = [this](const AlogEntry& entry, std::string& text) {
      return select(entry, text);
    };
    hooks.restart = [this] { restart(); };
    hooks.copy_header = copy_header;
    AlogSorter(SortOptions{}).sort(reader, *second_pass, out, hooks);
    return;
  }
  std::string text, final_text;
  bool have_final = false;
  AlogEntry entry;
  AlogLineKind kind;
  while (reader.next(entry, kind)) {
    if (kind == AlogLineKind::Comment) {
      if (copy_header) out.writeLine(entry.line);
      continue;
    }
    if (kind != AlogLineKind::Entry || !select(entry, text)) continue;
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
