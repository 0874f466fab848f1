#include "UTimerScript.h"

#include <algorithm>
#include <iomanip>

#include "MBUtils.h"
#include "MOOSRandomSeed.h"
#include "TimerScriptParams.h"

namespace {
constexpr size_t kRecentPosts = 8;
}  // namespace

UTimerScript::UTimerScript() {
  SetAppSynopsis(
      "uTimerScript posts a script of configured events to the MOOSDB, each at its time "
      "after the script starts. The script may be paused, forwarded, reset, conditioned on "
      "logic conditions, time-warped and given random times and values.");
  auto event = [this](const std::string& v, std::string& why) {
    auto parsed = ScriptEvent::parse(v, why);
    if (parsed) m_config.events.push_back(*parsed);
    return parsed.has_value();
  };
  auto rand_var = [this](const std::string& v, std::string& why) {
    auto parsed = ScriptRandomVar::parse(v, why);
    if (parsed) m_config.rand_vars.push_back(*parsed);
    return parsed.has_value();
  };
  auto range = [](const std::string& what, TimeRange& target, bool positive) {
    return [what, &target, positive](const std::string& v, std::string& why) {
      return parseRangeParam(what, v, positive, target, why);
    };
  };
  const std::string rand_var_form =
      "varname=<name>, min=<v>, max=<v>, key=<at_start|at_reset|at_post>";
  Params()
      .add("event", "var=<VAR>, val=<value>[, time=<t>|<lo>:<hi>] | quit", "none",
           "an event of the script (repeatable)", event, true)
      .keepQuotes()
      .add("rand_var", rand_var_form, "none", "a random-variable macro (repeatable)", rand_var,
           true)
      .add("randvar", rand_var_form, "none", "same as rand_var", rand_var, true)
      .add(
          "condition", "logic condition", "none", "must hold for the script to unfold (repeatable)",
          [this](const std::string& v, std::string& why) {
            LogicParseResult parsed = LogicCondition::parse(v);
            if (!parsed.ok()) return why = "bad logic condition: " + parsed.error.describe(), false;
            m_conditions.push_back(*parsed.condition);
            return true;
          },
          true)
      .add("delay_reset", "seconds | <lo>:<hi>", "0", "added to event times after each reset",
           range("a delay", m_config.delay_reset, false))
      .add("delay_start", "seconds | <lo>:<hi>", "0", "added to event times on the first pass",
           range("a delay", m_config.delay_start, false))
      .add("forward_var", m_forward_var, "variable cueing a jump forward in time")
      .add("paused", m_config.paused, "script paused at launch")
      .add("pause_var", m_pause_var, "variable cueing pause: true, false or toggle")
      .add("reset_max", "n >= 0 | nolimit", "nolimit", "maximum number of resets",
           [this](const std::string& v, std::string& why) {
             return parseResetMax(v, m_config, why);
           })
      .add("reset_time", "none | all-posted | end | seconds", "none", "when the script resets",
           [this](const std::string& v, std::string& why) {
             return parseResetTime(v, m_config, why);
           })
      .add("reset_var", m_reset_var, "variable cueing a reset: true or reset")
      .add("script_atomic", m_config.script_atomic,
           "once started, the script completes even if conditions fail")
      .add("script_name", m_config.script_name, "name in the status string")
      .add("shuffle", m_config.shuffle, "redraw random event times on each reset")
      .add("status_var", m_status_var, "variable for the status string")
      .add("time_warp", "warp | <lo>:<hi>", "1", "script time per MOOS second",
           range("a warp", m_config.time_warp, true))
      .add("upon_awake", "n/a | reset | restart", "n/a",
           "reset or restart when the conditions become met again",
           [this](const std::string& v, std::string& why) {
             return parseUponAwake(v, m_config, why);
           })
      .add("verbose", m_verbose, "show recent posts in the terminal report")
      .add("block_on", m_block_on, "apps that must be in DB_CLIENTS before the script starts")
      .add("time_zero", "script_start | db_start", "script_start",
           "the time event times count from", [this](const std::string& v, std::string& why) {
             const std::string t = tolower(v);
             if (t != "script_start" && t != "db_start")
               return why = "expected script_start or db_start", false;
             m_time_zero_db = t == "db_start";
             return true;
           });
  Interface()
      .subscribes("EXITED_NORMALLY", "our own quit post coming back: time to exit")
      .subscribes("UTS_NEXT", "\"next\": jump to the next event")
      .subscribes("UTS_RESET", "\"true\" or \"reset\": reset the script (reset_var)")
      .subscribes("UTS_FORWARD",
                  "<= 0: to the next event, > 0: forward that many seconds "
                  "(forward_var)")
      .subscribes("UTS_PAUSE", "true, false or toggle (pause_var)")
      .subscribes("DB_UPTIME", "for $[DBTIME] and time_zero = db_start")
      .subscribes("DB_CLIENTS", "for block_on")
      .subscribes("<condition variables>", "what the conditions read")
      .publishes("<event variables>", "the script's events")
      .publishes("UTS_STATUS", "script progress (status_var)")
      .publishes("EXITED_NORMALLY", "the app name, when the quit event comes");
}

bool UTimerScript::OnStartUp() {
  AppCastingMOOSApp::OnStartUp();
  if (m_config.events.empty()) reportConfigWarning("no event configured: nothing to post");
  if (m_config.reset_max >= 0 && m_config.reset_time == TimerScriptConfig::ResetTime::None)
    reportEvent("reset_max given with reset_time = none: only cued resets happen");
  m_script = std::make_unique<TimerScript>(m_config, MOOSRandomSeed(GetAppName()));
  registerVariables();
  return true;
}

bool UTimerScript::OnConnectToServer() {
  AppCastingMOOSApp::OnConnectToServer();
  registerVariables();
  return true;
}

void UTimerScript::registerVariables() {
  for (const std::string& var : {std::string("EXITED_NORMALLY"), std::string("UTS_NEXT"),
                                 m_reset_var, m_forward_var, m_pause_var, std::string("DB_UPTIME")})
    Register(var, 0);
  if (!m_block_on.empty()) Register("DB_CLIENTS", 0);
  for (const LogicCondition& condition : m_conditions)
    for (const std::string& var : condition.getVarNames()) Register(var, 0);
}

bool UTimerScript::OnNewMail(MOOSMSG_LIST& mail) {
  AppCastingMOOSApp::OnNewMail(mail);
  for (const CMOOSMsg& msg : mail) handleMail(msg);
  return true;
}

void UTimerScript::handleMail(const CMOOSMsg& msg) {
  const std::string& key = msg.GetKey();
  const std::string text = msg.IsDouble() ? doubleToStringX(msg.GetDouble(), 6) : msg.GetString();
  if (msg.IsDouble())
    m_values.set(key, msg.GetDouble());
  else
    m_values.set(key, msg.GetString());

  if (key == "EXITED_NORMALLY") {
    if (m_quitting && msg.GetString() == GetAppName() && msg.GetSource() == GetAppName())
      RequestQuit();
  } else if (key == m_pause_var) {
    if (!m_script->handlePause(text))
      reportRunWarning(key + ": expected true, false or toggle, got '" + text + "'");
  } else if (key == m_reset_var) {
    const std::string v = tolower(text);
    if (v == "true" || v == "reset") {
      if (!m_script->reset()) reportEvent("Reset refused: reset_max reached");
    } else {
      reportRunWarning(key + ": expected true or reset, got '" + text + "'");
    }
  } else if (key == m_forward_var) {
    double amount = 0;
    if (msg.IsDouble() || setDoubleOnString(amount, text))
      m_script->forward(msg.IsDouble() ? msg.GetDouble() : amount);
    else
      reportRunWarning(key + ": expected a number, got '" + text + "'");
  } else if (key == "UTS_NEXT") {
    if (MOOSStrCmp(text, "next"))
      m_script->forward(0);
    else
      reportRunWarning("UTS_NEXT: expected next, got '" + text + "'");
  } else if (key == "DB_UPTIME" && msg.IsDouble()) {
    m_script->setDBStartTime(msg.GetTime() - msg.GetDouble());
    m_db_start_known = true;
  } else if (key == "DB_CLIENTS") {
    m_db_clients = parseString(msg.GetString(), ',');
    for (std::string& client : m_db_clients) client = stripBlankEnds(client);
  }
}

bool UTimerScript::blocked() const {
  if (m_time_zero_db && !m_db_start_known) return true;
  return !std::all_of(m_block_on.begin(), m_block_on.end(), [this](const std::string& app) {
    return std::find(m_db_clients.begin(), m_db_clients.end(), app) != m_db_clients.end();
  });
}

bool UTimerScript::conditionsOk() const {
  return std::all_of(m_conditions.begin(), m_conditions.end(),
                     [this](const LogicCondition& c) { return c.evaluate(m_values); });
}

void UTimerScript::makePost(const ScriptPost& post) {
  if (post.quit) {
    // Quit once this comes back: every post made before it has then reached the MOOSDB.
    Notify("EXITED_NORMALLY", GetAppName());
    m_quitting = true;
    reportEvent("Quit event: EXITED_NORMALLY=" + GetAppName());
    return;
  }
  if (post.number)
    Notify(post.var, *post.number);
  else
    Notify(post.var, post.text);
  m_recent.push_back(post);
  if (m_recent.size() > kRecentPosts) m_recent.pop_front();
}

bool UTimerScript::Iterate() {
  AppCastingMOOSApp::Iterate();
  if (!blocked()) {
    const double now = m_curr_time;
    if (m_time_zero_db && !m_zero_applied) {
      // Event times count from the MOOSDB's start: the script begins that far along.
      m_script->update(now);
      m_script->forward(std::max(0.0, now - (m_script->dbStartTime())));
      m_zero_applied = true;
    }
    m_script->setConditionsOk(conditionsOk());
    for (const ScriptPost& post : m_script->update(now)) makePost(post);
    for (const std::string& event : m_script->takeEvents()) reportEvent(event);
    if (m_script->statusDue(now)) {
      Notify(m_status_var, m_script->statusString());
      m_script->statusPosted(now);
    }
  }
  AppCastingMOOSApp::PostReport();
  return true;
}

bool UTimerScript::buildReport() {
  const TimerScript& s = *m_script;
  const TimerScriptConfig& c = s.config();
  auto withRange = [](double value, const TimeRange& range) {
    return doubleToStringX(value, 2) + (range.isRange() ? " " + range.text() : "");
  };
  m_msgs << "Current Script Information:\n"
         << "  Elements: " << s.size() << "("
         << (s.lastPostedIndex() ? std::to_string(*s.lastPostedIndex()) : "-") << ")\n"
         << "  Reinit: " << s.resets() << "\n"
         << "  Time Warp: " << withRange(s.timeWarp(), c.time_warp) << "\n"
         << "  Delay Start: " << withRange(s.delayStart(), c.delay_start) << "\n"
         << "  Delay Reset: " << withRange(s.nextDelayReset(), c.delay_reset) << "\n"
         << "  Paused: " << boolToString(s.paused()) << "\n"
         << "  ConditionsOK: " << boolToString(s.conditionsOk()) << "\n";
  if (blocked()) {
    m_msgs << "  Blocked on:";
    for (const std::string& app : m_block_on) m_msgs << " " << app;
    m_msgs << (m_time_zero_db && !m_db_start_known ? " (and DB_UPTIME)" : "") << "\n";
  }
  m_msgs << "\n";
  if (!s.randomVars().empty()) {
    m_msgs << std::left << std::setw(11) << "RandomVar" << std::setw(10) << "Type" << std::setw(8)
           << "Min" << std::setw(8) << "Max"
           << "Parameters\n"
           << std::setw(11) << "---------" << std::setw(10) << "-------" << std::setw(8) << "---"
           << std::setw(8) << "---"
           << "----------\n";
    for (const ScriptRandomVar& v : s.randomVars())
      m_msgs << std::setw(11) << v.name() << std::setw(10) << v.typeText() << std::setw(8)
             << doubleToStringX(v.min(), 3) << std::setw(8) << doubleToStringX(v.max(), 3)
             << v.parameters() << "\n";
    m_msgs << "\n";
  }
  if (!m_verbose) return true;
  m_msgs << std::left << std::setw(9) << "P/Tot" << std::setw(8) << "P/Loc" << std::setw(10)
         << "T/Total" << std::setw(9) << "T/Local"
         << "Variable/Var\n"
         << std::setw(9) << "-----" << std::setw(8) << "-----" << std::setw(10) << "-------"
         << std::setw(9) << "-------"
         << "------------\n";
  for (const ScriptPost& p : m_recent)
    m_msgs << std::setw(9) << p.total_count << std::setw(8) << p.index << std::setw(10)
           << doubleToString(p.total_time, 2) << std::setw(9) << doubleToString(p.local_time, 2)
           << p.var << " = " << p.text << "\n";
  return true;
}
