#include "PMissionEval.h"

#include <algorithm>
#include <ctime>
#include <iomanip>
#include <set>

#include "MBUtils.h"
#include "MacroExpander.h"
#include "WebOption.h"

namespace {

// The built-in macros (guide ch. 67.3.5); any other macro names a MOOS variable.
const char* const kBuiltInMacros[] = {
    "GRADE",        "MHASH_SHORT", "MHASH_LSHORT", "MHASH",     "MISSION_HASH", "MHASH_UTC",
    "MISSION_FORM", "MISSION_MOD", "MMOD",         "WALL_TIME", "DATE",         "TIME",
    "YEAR",         "MONTH",       "DAY",          "HOUR",      "MIN",          "SEC"};

bool isBuiltInMacro(const std::string& name) {
  return std::find(std::begin(kBuiltInMacros), std::end(kBuiltInMacros), name) !=
         std::end(kBuiltInMacros);
}

std::optional<std::string> clockMacro(const std::string& name, double unix_time) {
  const char* format = name == "DATE"    ? "%Y:%m:%d"
                       : name == "TIME"  ? "%H:%M:%S"
                       : name == "YEAR"  ? "%Y"
                       : name == "MONTH" ? "%m"
                       : name == "DAY"   ? "%d"
                       : name == "HOUR"  ? "%H"
                       : name == "MIN"   ? "%M"
                       : name == "SEC"   ? "%S"
                                         : nullptr;
  if (!format) return std::nullopt;
  const std::time_t t = static_cast<std::time_t>(unix_time);
  std::tm local{};
  localtime_r(&t, &local);
  char text[32];
  std::strftime(text, sizeof text, format, &local);
  return std::string(text);
}

std::string valueText(const LogicValue& v) {
  return v.isNumber() ? doubleToStringX(v.number(), 6) : v.string();
}

}  // namespace

PMissionEval::PMissionEval() {
  SetAppSynopsis(
      "pMissionEval grades a mission: when the lead conditions of each aspect of its logic "
      "sequence hold, the mission passes if all pass conditions hold and no fail condition "
      "does. It then posts its flags, MISSION_RESULT and MISSION_EVALUATED, and appends a "
      "line to the report file. The order of the condition lines matters.");
  declareParams();
  Interface()
      .subscribes("<condition variables>", "everything the conditions read")
      .subscribes("<macro variables>", "every $[VAR] in flags and report columns")
      .subscribes("DB_UPTIME", "for $[WALL_TIME]")
      .subscribes("MISSION_HASH", "for $[MHASH], $[MHASH_SHORT], $[MHASH_LSHORT], $[MHASH_UTC]")
      .publishes("MISSION_LCHECK_STAT",
                 "where the check stands: unmet_lead_cond: [..], pass, "
                 "fail: aspect N: ..")
      .publishes("MISSION_RESULT", "the grade, pass or fail, once evaluated")
      .publishes("MISSION_EVALUATED", "true, once evaluated")
      .publishes("<flag variables>", "pass_flag, fail_flag and result_flag postings");
}

void PMissionEval::PrintHelp(std::ostream& out) const {
  AppCastingMOOSApp::PrintHelp(out);
  out << "\nOptions of pMissionEval:\n";
  printWebOptionHelp(out);
}

void PMissionEval::declareParams() {
  ParamTable& t = Params();
  auto condition = [this](ConditionKind kind) {
    return [this, kind](const std::string& v, std::string& why) {
      LogicParseResult parsed = LogicCondition::parse(v);
      if (!parsed.ok()) return why = parsed.error.describe(), false;
      m_sequence.add(kind, *parsed.condition);
      return true;
    };
  };
  auto flag = [](std::vector<MissionFlag>& into) {
    return [&into](const std::string& v, std::string& why) {
      auto parsed = MissionFlag::parse(v);
      if (!parsed) return why = "expected VAR=value", false;
      into.push_back(*parsed);
      return true;
    };
  };
  auto column = [this](const std::string& v, std::string&) {
    m_report_columns.push_back(v);
    return true;
  };
  t.add("lead_condition", "condition", "none", "must hold before the aspect is graded",
        condition(ConditionKind::Lead), true)
      .add("pass_condition", "condition", "none", "must hold for the aspect to pass",
           condition(ConditionKind::Pass), true)
      .add("fail_condition", "condition", "none", "must not hold for the aspect to pass",
           condition(ConditionKind::Fail), true)
      .add("pass_flag", "VAR=value", "none", "posted once evaluated, if passed", flag(m_pass_flags),
           true)
      .add("fail_flag", "VAR=value", "none", "posted once evaluated, if failed", flag(m_fail_flags),
           true)
      .add("result_flag", "VAR=value", "none", "posted once evaluated", flag(m_result_flags), true)
      .add("mission_form", m_mission_form, "the mission's name, for $[MISSION_FORM]")
      .add("mission_mod", m_mission_mod, "the mission variant, for $[MISSION_MOD]")
      .add("report_column", "text", "none", "a column of the report line (macros expanded)", column,
           true)
      .add("result_col", "text", "none", "same as report_column (the guide uses both)", column,
           true)
      .add("report_file", m_report_file, "file the report line is appended to")
      .add("result_file", m_report_file, "same as report_file (the guide uses both)")
      .add("report_line_format", "white|csp", "white", "column separator: space or comma",
           [this](const std::string& v, std::string& why) {
             if (parseReportLineFormat(v, m_line_format)) return true;
             return why = "expected white or csp", false;
           });
}

bool PMissionEval::OnStartUp() {
  AppCastingMOOSApp::OnStartUp();
  if (m_sequence.empty())
    reportConfigWarning("no lead_condition, pass_condition or fail_condition: never evaluated");
  if (!m_report_columns.empty() && m_report_file.empty())
    reportConfigWarning("report columns without a report_file: no report line is written");
  registerVariables();
  return true;
}

bool PMissionEval::OnConnectToServer() {
  AppCastingMOOSApp::OnConnectToServer();
  registerVariables();
  return true;
}

std::vector<std::string> PMissionEval::variablesRead() const {
  std::vector<std::string> vars = m_sequence.variables();
  auto add = [&vars](const std::string& text) {
    for (const std::string& name : macroNames(text))
      if (!isBuiltInMacro(name) && std::find(vars.begin(), vars.end(), name) == vars.end())
        vars.push_back(name);
  };
  for (const auto* flags : {&m_pass_flags, &m_fail_flags, &m_result_flags})
    for (const MissionFlag& f : *flags) add(f.value);
  for (const std::string& c : m_report_columns) add(c);
  return vars;
}

void PMissionEval::registerVariables() {
  for (const std::string& var : variablesRead()) Register(var, 0);
  Register("DB_UPTIME", 0);
  Register("MISSION_HASH", 0);
}

bool PMissionEval::OnNewMail(MOOSMSG_LIST& mail) {
  AppCastingMOOSApp::OnNewMail(mail);
  // Conditions are checked at each instant of the mail's time line, not only once per
  // batch, so a value that is passed through quickly at a high time warp is still seen;
  // postings stamped alike (one helm iteration) are applied together first.
  std::optional<double> instant;
  for (const CMOOSMsg& msg : mail) {
    if (instant && msg.GetTime() != *instant) update();
    instant = msg.GetTime();
    const std::string& key = msg.GetKey();
    if (msg.IsDouble())
      m_values.set(key, msg.GetDouble());
    else
      m_values.set(key, msg.GetString());
    if (key == "MISSION_HASH")
      m_mhash = MissionHash::fromPosting(msg.GetString());
    else if (key == "DB_UPTIME" && msg.IsDouble())
      m_db_uptime = msg.GetDouble();
    reportEvent("Mail:" + key);
  }
  update();
  return true;
}

void PMissionEval::update() {
  if (m_sequence.update(m_values)) finish();
}

std::optional<std::string> PMissionEval::macro(const std::string& name) const {
  if (name == "GRADE") return std::string(gradeText(grade()));
  if (name == "MISSION_FORM") return m_mission_form;
  if (name == "MISSION_MOD" || name == "MMOD") return m_mission_mod;
  if (name == "WALL_TIME") {
    if (!m_db_uptime) return std::nullopt;
    return doubleToString(*m_db_uptime / GetMOOSTimeWarp(), 2);
  }
  if (name == "MHASH_SHORT" || name == "MHASH_LSHORT" || name == "MHASH_UTC" || name == "MHASH" ||
      name == "MISSION_HASH") {
    if (!m_mhash) return std::nullopt;
    if (name == "MHASH_SHORT") return m_mhash->shortForm();
    if (name == "MHASH_LSHORT") return m_mhash->longShort();
    if (name == "MHASH_UTC") return m_mhash->utc;
    return m_mhash->posting();
  }
  if (auto clock = clockMacro(name, MOOSPacingTime())) return clock;
  if (auto v = m_values.lookup(name)) return valueText(*v);
  return std::nullopt;
}

std::string PMissionEval::expand(const std::string& text) const {
  return expandMacros(text, [this](const std::string& name) { return macro(name); });
}

void PMissionEval::postFlags(const std::vector<MissionFlag>& flags, std::set<std::string>& posted) {
  for (const MissionFlag& f : flags) {
    const std::string value = expand(f.value);
    if (auto number = f.numberValue(value))
      Notify(f.var, *number);
    else
      Notify(f.var, value);
    posted.insert(f.var);
  }
}

void PMissionEval::finish() {
  reportEvent(std::string("Mission evaluated: ") + gradeText(grade()));
  // The line is written before MISSION_EVALUATED goes out, so a script that stops waiting
  // on that posting (uMayFinish) finds its result already in the file.
  if (!m_report_file.empty() && !m_report_columns.empty()) {
    std::vector<std::string> columns;
    for (const std::string& c : m_report_columns) columns.push_back(expand(c));
    m_latest_line = makeReportLine(columns, m_line_format);
    std::string why;
    if (!appendReportLine(m_report_file, m_latest_line, why)) reportRunWarning(why);
  }
  std::set<std::string> posted;
  postFlags(grade() == MissionGrade::Pass ? m_pass_flags : m_fail_flags, posted);
  postFlags(m_result_flags, posted);
  Notify("MISSION_LCHECK_STAT", m_sequence.checkStatus());
  m_posted_check_status = m_sequence.checkStatus();
  // The built-in postings give way to flags the user aimed at the same variables (the
  // guide's examples all configure result_flag = MISSION_EVALUATED = true).
  if (!posted.count("MISSION_RESULT")) Notify("MISSION_RESULT", gradeText(grade()));
  if (!posted.count("MISSION_EVALUATED")) Notify("MISSION_EVALUATED", "true");
}

bool PMissionEval::Iterate() {
  AppCastingMOOSApp::Iterate();
  update();  // an aspect without lead conditions is graded without waiting for mail
  if (IsConnected() && m_sequence.checkStatus() != m_posted_check_status) {
    Notify("MISSION_LCHECK_STAT", m_sequence.checkStatus());
    m_posted_check_status = m_sequence.checkStatus();
  }
  AppCastingMOOSApp::PostReport();
  return true;
}

bool PMissionEval::buildReport() {
  const std::string bar(67, '=');
  m_msgs << "Overall State: " << gradeText(grade()) << "\n" << bar << "\n";
  m_msgs << "logic_tests_stat: " << m_sequence.checkStatus() << "\n"
         << "    result flags: " << m_result_flags.size() << "\n"
         << "      pass flags: " << m_pass_flags.size() << "\n"
         << "      fail flags: " << m_fail_flags.size() << "\n"
         << "      curr_index: " << m_sequence.currentIndex() << "\n"
         << "     report_file: " << m_report_file << "\n\n";

  m_msgs << bar << "\nSupported Macros:\n" << bar << "\n\n";
  std::vector<std::string> names(std::begin(kBuiltInMacros), std::end(kBuiltInMacros));
  for (const std::string& var : variablesRead())
    if (std::find(names.begin(), names.end(), var) == names.end()) names.push_back(var);
  std::sort(names.begin(), names.end());
  m_msgs << std::left << std::setw(14) << "Macro"
         << "CurrVal\n"
         << std::setw(14) << "-----"
         << "-------\n";
  for (const std::string& n : names) m_msgs << std::setw(14) << n << macro(n).value_or("") << "\n";

  m_msgs << "\n" << bar << "\nLogic Sequence:\n" << bar << "\n\n";
  m_msgs << "Index  Status   Lead  Pass  Fail\n-----  -------  ----  ----  ----\n";
  const auto& aspects = m_sequence.aspects();
  for (size_t i = 0; i < aspects.size(); ++i)
    m_msgs << std::setw(7) << i << std::setw(9) << m_sequence.aspectStatus(i) << std::setw(6)
           << aspects[i].lead.size() << std::setw(6) << aspects[i].pass.size()
           << aspects[i].fail.size() << "\n";

  m_msgs << "\n"
         << bar << "\nReporting:\n"
         << bar << "\n"
         << "  report_file: " << m_report_file << "\n";
  for (const std::string& c : m_report_columns) m_msgs << "   report_col: " << c << "\n";
  m_msgs << "  latest_line: " << m_latest_line << "\n";
  return true;
}
