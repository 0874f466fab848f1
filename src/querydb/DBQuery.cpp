#include "DBQuery.h"

#include <algorithm>
#include <sstream>

#include "MBUtils.h"

namespace {

bool addCondition(std::vector<LogicCondition>& to, const std::string& text, std::string& why) {
  LogicParseResult parsed = LogicCondition::parse(stripBlankEnds(text));
  if (!parsed.ok()) {
    why = "bad logic condition \"" + text + "\": " + parsed.error.describe();
    return false;
  }
  to.push_back(*parsed.condition);
  return true;
}

// The original pads each section title to 45 columns and ends its bar with a space.
std::string sectionHead(const std::string& title) {
  std::string head = "InfoBuffer: (" + title + ")";
  head.resize(std::max<size_t>(head.size(), 45), ' ');
  return head + "\n" + std::string(44, '=') + " \n";
}

}  // namespace

bool DBQuery::addPassCondition(const std::string& text, std::string& why) {
  return addCondition(pass_, text, why);
}

bool DBQuery::addFailCondition(const std::string& text, std::string& why) {
  return addCondition(fail_, text, why);
}

void DBQuery::addCheckVar(const std::string& var) {
  const std::string v = stripBlankEnds(var);
  if (!v.empty()) addUnique(check_vars_, v);
}

std::vector<std::string> DBQuery::namesOf(const std::vector<LogicCondition>& conditions) const {
  std::vector<std::string> out;
  for (const LogicCondition& c : conditions)
    for (const std::string& v : c.getVarNames()) addUnique(out, v);
  return out;
}

std::vector<std::string> DBQuery::variables() const {
  std::vector<std::string> out = namesOf(pass_);
  for (const std::string& v : namesOf(fail_)) addUnique(out, v);
  for (const std::string& v : check_vars_) addUnique(out, v);
  return out;
}

void DBQuery::onValue(const std::string& var, LogicValue value) {
  shown_[var] = value.isNumber() ? doubleToStringX(value.number(), 6) : value.string();
  values_.set(var, std::move(value));
}

DBQuery::Result DBQuery::evaluate() const {
  for (const LogicCondition& c : fail_)
    if (c.evaluate(values_)) return {Verdict::Fail, "fail: " + c.text()};
  for (const LogicCondition& c : pass_)
    if (!c.evaluate(values_)) return {Verdict::NotYet, "fail: " + c.text()};
  return {Verdict::Pass, "pass"};
}

// Only variables with a value appear; names are right-aligned to the longest shown. The
// original lists every value it holds under both condition headings.
std::string DBQuery::bufferText(const std::vector<std::string>& vars) const {
  std::vector<std::string> shown;
  size_t width = 0;
  for (const std::string& v : vars) {
    if (!shown_.count(v)) continue;
    shown.push_back(v);
    width = std::max(width, v.size());
  }
  std::sort(shown.begin(), shown.end());
  if (shown.empty()) return "<empty>\n";
  std::string out;
  for (const std::string& v : shown)
    out += std::string(width - v.size(), ' ') + v + "  " + shown_.at(v) + "\n";
  return out;
}

std::string DBQuery::report(const ReportState& s) const {
  std::ostringstream out;
  out << "Config:\n"
      << "  m_sServerHost: " << s.host << "\n"
      << "  m_lServErport: " << s.port << "\n"  // the original's spelling
      << "  Max Time:      " << (s.max_time ? doubleToStringX(*s.max_time, 2) : "n/a") << "\n"
      << "State:           \n"
      << "  Start Time:    " << doubleToString(s.start_time, 5) << "\n"
      << "  Curr Time:     " << doubleToString(s.now, 5) << "\n"
      << "  Elapsed Time:  " << (s.max_time ? doubleToString(s.now - s.start_time, 2) : "n/a")
      << "\n"
      << "  Exit Value:    " << s.exit_value << "\n"
      << "Config (pass/fail):\n"
      << "  pass_conditions: " << pass_.size() << "\n"
      << "  fail_conditions: " << fail_.size() << "\n"
      << "Result: " << evaluate().text << "\n\n\n";
  std::vector<std::string> condition_vars = namesOf(pass_);
  for (const std::string& v : namesOf(fail_)) addUnique(condition_vars, v);
  out << sectionHead("pass condition vars") << bufferText(condition_vars) << "\n"
      << sectionHead("fail condition vars") << bufferText(condition_vars) << "\n"
      << sectionHead("check vars") << bufferText(check_vars_) << "\n";
  return out.str();
}
