#include "LogicSequence.h"

#include <algorithm>
#include <istream>

#include "MBUtils.h"

namespace {

const LogicCondition* firstFailing(const std::vector<LogicCondition>& conditions,
                                   const LogicVariables& values) {
  for (const LogicCondition& c : conditions)
    if (!c.evaluate(values)) return &c;
  return nullptr;
}

const LogicCondition* firstHolding(const std::vector<LogicCondition>& conditions,
                                   const LogicVariables& values) {
  for (const LogicCondition& c : conditions)
    if (c.evaluate(values)) return &c;
  return nullptr;
}

}  // namespace

const char* gradeText(MissionGrade grade) {
  switch (grade) {
    case MissionGrade::Pass:
      return "pass";
    case MissionGrade::Fail:
      return "fail";
    case MissionGrade::Pending:
      break;
  }
  return "pending";
}

void LogicSequence::add(ConditionKind kind, const LogicCondition& condition) {
  const bool lead = kind == ConditionKind::Lead;
  if (aspects_.empty() || (lead && !last_was_lead_)) aspects_.emplace_back();
  Aspect& a = aspects_.back();
  (lead ? a.lead : kind == ConditionKind::Pass ? a.pass : a.fail).push_back(condition);
  last_was_lead_ = lead;
  if (status_ == "no_conditions") status_ = "unevaluated";
}

bool LogicSequence::parse(std::istream& in, std::string& error) {
  *this = LogicSequence();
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
    add(key == "lead_condition"   ? ConditionKind::Lead
        : key == "pass_condition" ? ConditionKind::Pass
                                  : ConditionKind::Fail,
        *parsed.condition);
  }
  if (aspects_.empty()) {
    error = "no conditions found";
    return false;
  }
  return true;
}

std::vector<std::string> LogicSequence::variables() const {
  std::vector<std::string> vars;
  for (const Aspect& a : aspects_)
    for (const auto* list : {&a.lead, &a.pass, &a.fail})
      for (const LogicCondition& c : *list)
        for (const std::string& v : c.getVarNames())
          if (std::find(vars.begin(), vars.end(), v) == vars.end()) vars.push_back(v);
  return vars;
}

bool LogicSequence::update(const LogicVariables& values) {
  if (grade_ != MissionGrade::Pending || aspects_.empty()) return false;
  while (index_ < aspects_.size()) {
    Aspect& a = aspects_[index_];
    if (const LogicCondition* waiting = firstFailing(a.lead, values)) {
      status_ = "unmet_lead_cond: [" + waiting->text() + "]";
      return false;
    }
    const LogicCondition* unmet = firstFailing(a.pass, values);
    const LogicCondition* met = unmet ? nullptr : firstHolding(a.fail, values);
    if (unmet || met) {
      a.grade = grade_ = MissionGrade::Fail;
      status_ = "fail: aspect " + std::to_string(index_) + ": " +
                (unmet ? "unmet_pass_cond: [" + unmet->text() : "met_fail_cond: [" + met->text()) +
                "]";
      return true;
    }
    a.grade = MissionGrade::Pass;
    ++index_;
  }
  grade_ = MissionGrade::Pass;
  status_ = "pass";
  return true;
}

std::string LogicSequence::aspectStatus(size_t index) const {
  if (index >= aspects_.size()) return "";
  if (aspects_[index].grade != MissionGrade::Pending) return gradeText(aspects_[index].grade);
  return index == index_ ? "current" : "pending";
}
