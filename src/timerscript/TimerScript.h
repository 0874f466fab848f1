// The uTimerScript engine (guide ch. 48): a script of timed posts unfolding on a script
// clock that the app advances with MOOS time. Pausing, logic conditions (evaluated by the
// app, given as conditions_ok), forwarding, resets, restarts, time warps and start/reset
// delays act on that clock; the posts due at each update are returned for the app to make.
#pragma once

#include <optional>
#include <random>
#include <string>
#include <vector>

#include "ScriptEvent.h"
#include "ScriptRandomVar.h"
#include "TimeRange.h"

struct TimerScriptConfig {
  enum class ResetTime { None, AllPosted, Elapsed };
  enum class UponAwake { None, Reset, Restart };

  std::vector<ScriptEvent> events;  // in configuration order
  std::vector<ScriptRandomVar> rand_vars;
  bool paused = false;
  ResetTime reset_time = ResetTime::None;
  double reset_after = 0;  // script seconds, for ResetTime::Elapsed
  int reset_max = -1;      // -1: no limit
  bool shuffle = true;
  UponAwake upon_awake = UponAwake::None;
  TimeRange delay_start;
  TimeRange delay_reset;
  TimeRange time_warp{1, 1};
  bool script_atomic = false;
  std::string script_name = "unnamed";
};

// One post due now. A quit event has `quit` set and no variable.
struct ScriptPost {
  std::string var;
  std::string text;
  std::optional<double> number;  // set when the value posts as a double
  bool quit = false;
  size_t index = 0;          // position in the time-ordered script
  unsigned total_count = 0;  // posts since the app started, this one included
  double total_time = 0;     // since the script first started (MOOS seconds)
  double local_time = 0;     // since the latest (re)start (MOOS seconds)
};

class TimerScript {
 public:
  TimerScript(TimerScriptConfig config, unsigned seed);

  // Advances the script clock to MOOS time `now` and returns the posts that came due, in
  // script order. Resets due by reset_time happen here too.
  std::vector<ScriptPost> update(double now);

  // UTS_PAUSE: "true", "false" or "toggle" (any case). False for anything else.
  bool handlePause(const std::string& value);
  // UTS_FORWARD: <= 0 jumps to the next pending event, > 0 adds that many script seconds.
  void forward(double amount);
  // UTS_RESET or the upon_awake policy. False when reset_max is used up.
  bool reset(bool restart = false);
  // The app's verdict on the logic conditions; a change from unmet to met wakes the script.
  void setConditionsOk(bool ok);
  // MOOS time at which the MOOSDB started (from DB_UPTIME), for $[DBTIME].
  void setDBStartTime(double t) { m_db_start = t; }
  double dbStartTime() const { return m_db_start; }

  // UTS_STATUS is due: 2 s since the last one, or something changed (guide 48.5.3).
  bool statusDue(double now) const;
  std::string statusString() const;
  void statusPosted(double now);

  // "Script Start. Warp=1, DelayStart=0.0, DelayReset=0.0" style lines for the appcast
  // events, taken by the caller.
  std::vector<std::string> takeEvents();

  const TimerScriptConfig& config() const { return m_config; }
  size_t size() const { return m_entries.size(); }
  size_t postedCount() const;
  std::optional<size_t> lastPostedIndex() const { return m_last_index; }
  unsigned resets() const { return m_resets; }
  double elapsed() const { return m_elapsed; }
  double timeWarp() const { return m_warp; }
  double currentDelay() const { return m_delay; }
  double delayStart() const { return m_delay_start; }
  double nextDelayReset() const { return m_next_delay_reset; }
  bool paused() const { return m_paused; }
  bool conditionsOk() const { return m_conditions_ok; }
  bool finished() const;
  const std::vector<ScriptRandomVar>& randomVars() const { return m_rand_vars; }

 private:
  struct Entry {
    const ScriptEvent* event;
    size_t config_order;
    double time = 0;  // drawn from the event's range
    bool posted = false;
  };

  void drawTimes();
  void drawRandomVars(ScriptRandomVar::Key key);
  bool running() const;
  bool inProgress() const;
  ScriptPost makePost(Entry& entry, size_t index, double now);
  std::optional<std::string> macro(const std::string& name, size_t index, double now) const;
  void startPass(double now);
  void syncConditions();

  TimerScriptConfig m_config;
  std::mt19937 m_rng;
  std::vector<Entry> m_entries;
  std::vector<ScriptRandomVar> m_rand_vars;

  bool m_started = false;
  double m_last_update = 0;
  double m_start_time = 0;     // MOOS time of the first update
  double m_pass_start = 0;     // MOOS time of the latest (re)start
  double m_db_start = -1;      // unknown until set
  double m_elapsed = 0;        // script seconds in this pass
  double m_warp = 1;
  double m_delay = 0;          // delay of this pass
  double m_delay_start = 0;
  double m_next_delay_reset = 0;
  bool m_paused = false;
  bool m_conditions_ok = true;   // as the app last reported them
  bool m_effective_ok = true;    // what the script acts on (held during an atomic pass)
  bool m_conditions_seen_ok = false;
  bool m_wake_pending = false;
  unsigned m_count = 0;   // posts this pass
  unsigned m_tcount = 0;  // posts since the app started
  unsigned m_resets = 0;
  std::optional<size_t> m_last_index;

  bool m_status_changed = true;
  double m_last_status = -1;
  std::vector<std::string> m_events;
};
