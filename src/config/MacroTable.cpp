#include "MacroTable.h"

#include "MBUtils.h"

namespace {

// Bounds the work on a line whose macros refer to themselves; the original gives up
// after about this many substitutions, and so do we.
constexpr int kMaxSubstitutions = 100;

size_t findReference(const std::string& s, size_t from) {
  size_t dollar = s.find("$(", from);
  size_t percent = s.find("%(", from);
  return std::min(dollar, percent);
}

bool hasReference(const std::string& s) { return findReference(s, 0) != std::string::npos; }

}  // namespace

std::optional<std::string> MacroTable::define(const std::string& name, const std::string& value) {
  std::optional<std::string> old = find(name);
  macros_[name] = value;
  return old;
}

bool MacroTable::isDefined(const std::string& name) const { return macros_.count(name) > 0; }

std::optional<std::string> MacroTable::find(const std::string& name) const {
  auto it = macros_.find(name);
  if (it == macros_.end()) return std::nullopt;
  return it->second;
}

std::string MacroTable::valueOrEmpty(const std::string& name) const {
  return find(name).value_or("");
}

bool MacroTable::hasValue(const std::string& name) const { return !valueOrEmpty(name).empty(); }

std::optional<std::string> MacroTable::resolve(const std::string& body, bool upper) const {
  std::optional<std::string> result;
  size_t eq = body.find('=');
  if (eq == std::string::npos) {
    result = find(body);
    if (result && *result == kDefinedMarker) result = "";
  } else {
    bool colon = eq > 0 && body[eq - 1] == ':';
    std::string name = body.substr(0, colon ? eq - 1 : eq);
    std::string fallback = body.substr(eq + 1);
    std::optional<std::string> value = find(name);
    if (value && *value == kDefinedMarker) value = "";
    // `=` falls back only when undefined, `:=` also when the value is empty.
    result = (!value || (colon && value->empty())) ? fallback : *value;
  }
  if (result && upper) result = toupper(*result);
  return result;
}

MacroTable::Expansion MacroTable::expand(const std::string& line) const {
  std::string s = line;
  int substitutions = 0;
  bool changed = true;
  while (changed && substitutions < kMaxSubstitutions) {
    changed = false;
    size_t p = 0;
    while (substitutions < kMaxSubstitutions && (p = findReference(s, p)) != std::string::npos) {
      size_t close = s.find(')', p + 2);
      if (close == std::string::npos) break;
      std::string body = s.substr(p + 2, close - p - 2);
      // An inner reference, as in `$(A=$(B))`, is resolved first.
      if (hasReference(body)) {
        ++p;
        continue;
      }
      std::optional<std::string> replacement = resolve(body, s[p] == '%');
      if (!replacement) {
        p = close + 1;
        continue;
      }
      if (s.compare(p, close - p + 1, *replacement) != 0) changed = true;
      s.replace(p, close - p + 1, *replacement);
      // Text just inserted is looked at in the next pass, not this one.
      p += replacement->size();
      ++substitutions;
    }
  }
  return {s, !hasReference(s)};
}
