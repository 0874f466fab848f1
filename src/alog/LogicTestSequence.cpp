#include "LogicTestSequence.h"

#include <algorithm>
#include <istream>
#include <ostream>

#include "MBUtils.h"

namespace {

const char* statusText(TestStatus s) {
  switch (s) {
    case TestStatus::Pass:
      return "pass";
    case TestStatus::Fail:
      return "fail";
    case TestStatus::Pending:
      break;
  }
  return "pending";
}

bool allHold(const std::vector<LogicCondition>& conditions, const LogicVariables& values) {
  return std::all_of(conditions.begin(), conditions.end(),
                     [&](const LogicCondition& c) { return c.evaluate(values); });
}

bool anyHolds(const std::vector<LogicCondition>& conditions, const LogicVariables& values) {
  return std::any_of(conditions.begin(), conditions.end(),
                     [&](const LogicCondition& c) { return c.evaluate(values); });
}

void printConditions(std::ostream& os, const char* label, const std::vector<LogicCondition>& cs) {
  os << label << " Conditions: ";
  if (cs.empty()) os << "(none)";
  for (size_t i = 0; i < cs.size(); ++i)
    os << (i ? ", " : "") << "(" << i + 1 << ") " << cs[i].text();
  os << "\n";
}

}  // namespace

bool LogicTestSequence::parse(std::istream& in, std::string& error) {
  aspects_.clear();
  bool last_was_lead = false;
  size_t line_number = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    const size_t comment = line.find("//");
    if (comment != std::string::npos) line.resize(comment);
    line = stripBlankEnds(line);
    if (line.empty()) continue;
    const size_t eq = line.find('=');
    const std::string key =
        eq == std::string::npos ? line : tolower(stripBlankEnds(line.substr(0, eq)));
    const std::string text = eq == std::string::npos ? "" : stripBlankEnds(line.substr(eq + 1));
    if (key != "lead_condition" && key != "pass_condition" && key != "fail_condition") {
      error = "line " + std::to_string(line_number) + ": expected lead_condition, " +
              "pass_condition or fail_condition, found: " + line;
      return false;
    }
    LogicParseResult parsed = LogicCondition::parse(text);
    if (!parsed.ok()) {
      error = "line " + std::to_string(line_number) + ": " + parsed.error.describe();
      return false;
    }
    const bool lead = key == "lead_condition";
    if (aspects_.empty() || (lead && !last_was_lead)) aspects_.emplace_back();
    Aspect& a = aspects_.back();
    (lead ? a.lead : key == "pass_condition" ? a.pass : a.fail).push_back(*parsed.condition);
    last_was_lead = lead;
  }
  if (aspects_.empty()) {
    error = "no conditions found";
    return false;
  }
  return true;
}

std::vector<std::string> LogicTestSequence::variables() const {
  std::vector<std::string> vars;
  for (const auto& a : aspects_) {
    for (const auto* list : {&a.lead, &a.pass, &a.fail}) {
      for (const auto& c : *list) {
        for (const auto& v : c.getVarNames()) {
          if (std::find(vars.begin(), vars.end(), v) == vars.end()) vars.push_back(v);
        }
      }
    }
  }
  return vars;
}

void LogicTestSequence::update(const LogicVariables& values) {
  // One posting may satisfy several aspects in a row (their leads can all hold at once).
  while (status_ == TestStatus::Pending && index_ < aspects_.size()) {
    Aspect& a = aspects_[index_];
    if (!allHold(a.lead, values)) return;
    const bool pass = allHold(a.pass, values) && !anyHolds(a.fail, values);
    a.status = pass ? TestStatus::Pass : TestStatus::Fail;
    ++index_;
    if (!pass) status_ = TestStatus::Fail;
  }
  if (status_ == TestStatus::Pending) status_ = TestStatus::Pass;
}

void LogicTestSequence::print(std::ostream& os) const {
  auto yes = [](bool b) { return b ? "true" : "false"; };
  os << "BEGIN ALogEvaluator LogicTestSequence ======\n";
  os << "LogicTestSequence: Total Aspects:" << aspects_.size() << "\n";
  os << "Enabled: true\nEvaluated: " << yes(evaluated()) << "\nSatisfied: " << yes(satisfied())
     << "\nStatus: " << statusText(status_) << "\n";
  for (size_t i = 0; i < aspects_.size(); ++i) {
    const Aspect& a = aspects_[i];
    os << "++++++ aspect[" << i << "] ++++++\n";
    printConditions(os, "Lead", a.lead);
    printConditions(os, "Pass", a.pass);
    printConditions(os, "Fail", a.fail);
    os << "Enabled(true), Evaluated(" << yes(a.status != TestStatus::Pending) << "), Satisfied("
       << yes(a.status == TestStatus::Pass) << "), Status(" << statusText(a.status) << ")\n";
  }
  os << "END ALogEvaluator LogicTestSequence ======\n";
}
