#include "TimerScript.h"

#include <algorithm>
#include <cstdio>

#include "MBUtils.h"
#include "ValueExpansion.h"

namespace {

// The status and event lines print delays with one decimal ("DelayStart=0.0").
std::string oneDecimal(double value) { return doubleToString(value, 1); }

std::string uponAwakeText(TimerScriptConfig::UponAwake policy) {
  switch (policy) {
    case TimerScriptConfig::UponAwake::Reset: return "reset";
    case TimerScriptConfig::UponAwake::Restart: return "restart";
    default: return "n/a";
  }
}

}  // namespace

TimerScript::TimerScript(TimerScriptConfig config, unsigned seed)
    : m_config(std::move(config)), m_rng(seed), m_rand_vars(m_config.rand_vars) {
  for (size_t i = 0; i < m_config.events.size(); ++i)
    for (int copy = 0; copy < m_config.events[i].amount; ++copy)
      m_entries.push_back(Entry{&m_config.events[i], i});
  m_paused = m_config.paused;
  drawTimes();
  m_warp = m_config.time_warp.sample(m_rng);
  m_delay_start = m_config.delay_start.sample(m_rng);
  m_delay = m_delay_start;
  m_next_delay_reset = m_config.delay_reset.sample(m_rng);
  for (ScriptRandomVar& var : m_rand_vars) var.draw(m_rng);
}

void TimerScript::drawTimes() {
  for (Entry& entry : m_entries) entry.time = entry.event->time.sample(m_rng);
  // Equal times keep their configuration order.
  std::stable_sort(m_entries.begin(), m_entries.end(), [](const Entry& a, const Entry& b) {
    return a.time < b.time || (a.time == b.time && a.config_order < b.config_order);
  });
}

void TimerScript::drawRandomVars(ScriptRandomVar::Key key) {
  for (ScriptRandomVar& var : m_rand_vars) {
    // An at_post variable is also redrawn on reset, as at_reset ones are.
    const bool redraw = var.key() == key || (key == ScriptRandomVar::Key::AtReset &&
                                             var.key() == ScriptRandomVar::Key::AtPost);
    if (redraw) var.draw(m_rng);
  }
}

size_t TimerScript::postedCount() const {
  return static_cast<size_t>(
      std::count_if(m_entries.begin(), m_entries.end(), [](const Entry& e) { return e.posted; }));
}

bool TimerScript::finished() const { return postedCount() == m_entries.size(); }

bool TimerScript::inProgress() const {
  const size_t posted = postedCount();
  return posted > 0 && posted < m_entries.size();
}

bool TimerScript::running() const { return !m_paused && m_effective_ok; }

void TimerScript::setConditionsOk(bool ok) {
  if (ok != m_conditions_ok) m_status_changed = true;
  m_conditions_ok = ok;
  // An atomic script that has begun ignores its conditions until its last post.
  if (m_config.script_atomic && inProgress()) return;
  syncConditions();
}

void TimerScript::syncConditions() {
  if (m_conditions_ok == m_effective_ok) return;
  // Waking is a change from unmet to met after having been met once: the first time the
  // conditions hold is the script's start, not a wake-up.
  if (m_conditions_ok && m_conditions_seen_ok &&
      m_config.upon_awake != TimerScriptConfig::UponAwake::None)
    m_wake_pending = true;
  m_effective_ok = m_conditions_ok;
  m_conditions_seen_ok = m_conditions_seen_ok || m_conditions_ok;
}

bool TimerScript::handlePause(const std::string& value) {
  const std::string v = tolower(stripBlankEnds(value));
  bool paused = m_paused;
  if (v == "true") paused = true;
  else if (v == "false") paused = false;
  else if (v == "toggle") paused = !m_paused;
  else return false;
  if (paused != m_paused) m_status_changed = true;
  m_paused = paused;
  return true;
}

void TimerScript::forward(double amount) {
  if (amount > 0) {
    m_elapsed += amount;
  } else {
    for (const Entry& entry : m_entries)
      if (!entry.posted) {
        m_elapsed = std::max(m_elapsed, entry.time + m_delay);
        break;
      }
  }
  m_status_changed = true;
}

bool TimerScript::reset(bool restart) {
  if (m_config.reset_max >= 0 && static_cast<int>(m_resets) >= m_config.reset_max) return false;
  ++m_resets;
  m_count = 0;
  for (Entry& entry : m_entries) entry.posted = false;
  if (m_config.shuffle) drawTimes();
  m_warp = m_config.time_warp.sample(m_rng);
  if (restart) {
    m_delay_start = m_config.delay_start.sample(m_rng);
    m_delay = m_delay_start;
  } else {
    m_delay = m_next_delay_reset;
  }
  m_next_delay_reset = m_config.delay_reset.sample(m_rng);
  drawRandomVars(ScriptRandomVar::Key::AtReset);
  m_elapsed = 0;
  m_pass_start = m_last_update;
  m_status_changed = true;
  m_events.push_back(std::string(restart ? "Script Restart" : "Script Re-Start") +
                     ". Warp=" + doubleToStringX(m_warp, 5) +
                     ", DelayStart=" + oneDecimal(restart ? m_delay : 0) +
                     ", DelayReset=" + oneDecimal(restart ? 0 : m_delay));
  return true;
}

std::optional<std::string> TimerScript::macro(const std::string& name, size_t index,
                                              double now) const {
  if (name == "DBTIME")
    return doubleToString(now - (m_db_start >= 0 ? m_db_start : m_start_time), 2);
  if (name == "UTCTIME" || name == "UTC") return doubleToString(now, 2);
  if (name == "TIME") return doubleToString(m_elapsed, 2);
  if (name == "COUNT") return std::to_string(m_count);
  if (name == "TCOUNT") return std::to_string(m_tcount);
  if (name == "IDX") {
    char padded[32];
    std::snprintf(padded, sizeof padded, "%03zu", index);
    return std::string(padded);
  }
  for (const ScriptRandomVar& var : m_rand_vars)
    if (var.name() == name) return var.valueText();
  return std::nullopt;
}

ScriptPost TimerScript::makePost(Entry& entry, size_t index, double now) {
  entry.posted = true;
  m_last_index = index;
  m_status_changed = true;
  ScriptPost post;
  post.index = index;
  post.total_time = now - m_start_time;
  post.local_time = now - m_pass_start;
  if (entry.event->quit) {
    post.quit = true;
    post.total_count = m_tcount;
    return post;
  }
  const ScriptEvent& event = *entry.event;
  post.var = event.var;
  post.text = expandScriptValue(event.value, [&](const std::string& name) {
    return macro(name, index, now);
  });
  double number = 0;
  // $[IDX] always posts as a string (guide 48.4.1); quotes force a string.
  const bool numeric = !event.quoted && event.value.find("$[IDX]") == std::string::npos &&
                       isNumber(post.text, false) && setDoubleOnString(number, post.text);
  if (numeric) post.number = number;
  ++m_count;
  post.total_count = ++m_tcount;
  drawRandomVars(ScriptRandomVar::Key::AtPost);
  return post;
}

void TimerScript::startPass(double now) {
  m_started = true;
  m_last_update = m_start_time = m_pass_start = now;
  m_events.push_back("Script Start. Warp=" + doubleToStringX(m_warp, 5) +
                     ", DelayStart=" + oneDecimal(m_delay_start) +
                     ", DelayReset=" + oneDecimal(0));
}

std::vector<ScriptPost> TimerScript::update(double now) {
  if (!m_started) startPass(now);
  if (m_wake_pending) {
    m_wake_pending = false;
    reset(m_config.upon_awake == TimerScriptConfig::UponAwake::Restart);
  }
  const double dt = std::max(0.0, now - m_last_update);
  m_last_update = now;
  std::vector<ScriptPost> posts;
  if (!running()) return posts;
  m_elapsed += dt * m_warp;
  for (size_t i = 0; i < m_entries.size(); ++i) {
    Entry& entry = m_entries[i];
    if (entry.posted) continue;
    if (entry.time + m_delay > m_elapsed) break;
    posts.push_back(makePost(entry, i, now));
  }
  const bool all_posted = !m_entries.empty() && finished();
  if (all_posted && !posts.empty() && m_config.script_atomic) syncConditions();
  using ResetTime = TimerScriptConfig::ResetTime;
  if ((m_config.reset_time == ResetTime::AllPosted && all_posted) ||
      (m_config.reset_time == ResetTime::Elapsed && m_elapsed >= m_config.reset_after))
    reset(false);
  return posts;
}

bool TimerScript::statusDue(double now) const {
  return m_status_changed || m_last_status < 0 || now - m_last_status >= 2;
}

void TimerScript::statusPosted(double now) {
  m_status_changed = false;
  m_last_status = now;
}

std::string TimerScript::statusString() const {
  const size_t posted = postedCount();
  const std::string max =
      m_config.reset_max < 0 ? "nolimit" : std::to_string(m_config.reset_max);
  return "name=" + m_config.script_name + ", elapsed_time=" + doubleToString(m_elapsed, 2) +
         ", posted=" + std::to_string(posted) +
         ", pending=" + std::to_string(m_entries.size() - posted) +
         ", paused=" + boolToString(m_paused) +
         ", conditions_ok=" + boolToString(m_conditions_ok) +
         ", time_warp=" + doubleToStringX(m_warp, 3) +
         ", start_delay=" + doubleToStringX(m_delay, 3) +
         ", shuffle=" + boolToString(m_config.shuffle) +
         ", upon_awake=" + uponAwakeText(m_config.upon_awake) +
         ", resets=" + std::to_string(m_resets) + "/" + max;
}

std::vector<std::string> TimerScript::takeEvents() {
  std::vector<std::string> events;
  events.swap(m_events);
  return events;
}
