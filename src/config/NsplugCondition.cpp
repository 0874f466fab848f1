#include "NsplugCondition.h"

#include <sstream>

#include "MBUtils.h"

namespace {

struct Clause {
  std::string name;
  std::string value;  // empty when the clause is a bare NAME
};

Clause splitClause(const std::string& text) {
  std::string rest = stripBlankEnds(text);
  size_t space = rest.find(' ');
  if (space == std::string::npos) return {rest, ""};
  return {rest.substr(0, space), stripBlankEnds(rest.substr(space + 1))};
}

// VALUE may name another macro, so `#ifdef MODE OTHER` compares two macros.
bool valueMatches(const std::string& actual, const std::string& wanted, const MacroTable& macros) {
  return actual == wanted || actual == macros.valueOrEmpty(wanted);
}

// In a disjunction a bare NAME needs a non-empty value, and NAME must be defined.
bool disjunctClause(const Clause& c, const MacroTable& macros) {
  if (c.name.empty() || !macros.isDefined(c.name)) return false;
  if (c.value.empty()) return macros.hasValue(c.name);
  return valueMatches(macros.valueOrEmpty(c.name), c.value, macros);
}

// In a conjunction a bare NAME only needs to be defined, and an undefined NAME compares
// as "" (so `MODE survey` holds when neither MODE nor a macro `survey` exists).
bool conjunctClause(const Clause& c, const MacroTable& macros) {
  if (c.name.empty()) return false;
  if (c.value.empty()) return macros.isDefined(c.name);
  return valueMatches(macros.valueOrEmpty(c.name), c.value, macros);
}

}  // namespace

IfdefCondition evaluateIfdef(const std::string& condition, const MacroTable& macros) {
  std::string cond = stripBlankEnds(condition);
  if (cond.empty()) return {};
  bool has_or = cond.find("||") != std::string::npos;
  bool has_and = cond.find("&&") != std::string::npos;
  if (has_or && has_and) return {false, true};
  if (has_and) {
    for (const std::string& part : parseString(cond, std::string("&&")))
      if (!conjunctClause(splitClause(part), macros)) return {};
    return {true, false};
  }
  for (const std::string& part : parseString(cond, std::string("||")))
    if (disjunctClause(splitClause(part), macros)) return {true, false};
  return {};
}

bool evaluateIfndef(const std::string& names, const MacroTable& macros) {
  std::istringstream words(names);
  bool any = false;
  for (std::string name; words >> name;) {
    any = true;
    if (macros.hasValue(name)) return false;
  }
  return any;
}
