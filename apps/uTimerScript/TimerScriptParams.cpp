#include "TimerScriptParams.h"

#include <cmath>

#include "MBUtils.h"

bool parseResetTime(const std::string& value, TimerScriptConfig& config, std::string& why) {
  const std::string v = tolower(value);
  double seconds = 0;
  if (v == "none") {
    config.reset_time = TimerScriptConfig::ResetTime::None;
  } else if (v == "all-posted" || v == "end") {
    config.reset_time = TimerScriptConfig::ResetTime::AllPosted;
  } else if (isNumber(v, false) && setDoubleOnString(seconds, v) && seconds > 0) {
    config.reset_time = TimerScriptConfig::ResetTime::Elapsed;
    config.reset_after = seconds;
  } else {
    why = "expected none, all-posted, end or a number of seconds > 0";
    return false;
  }
  return true;
}

bool parseResetMax(const std::string& value, TimerScriptConfig& config, std::string& why) {
  const std::string v = tolower(value);
  double amount = 0;
  if (v == "nolimit" || v == "unlimited" || v == "any") {
    config.reset_max = -1;
  } else if (isNumber(v, false) && setDoubleOnString(amount, v) && amount >= 0 &&
             amount == std::floor(amount)) {
    config.reset_max = static_cast<int>(amount);
  } else {
    why = "expected a whole number >= 0, nolimit, unlimited or any";
    return false;
  }
  return true;
}

bool parseUponAwake(const std::string& value, TimerScriptConfig& config, std::string& why) {
  const std::string v = tolower(value);
  if (v == "n/a" || v == "none")
    config.upon_awake = TimerScriptConfig::UponAwake::None;
  else if (v == "reset")
    config.upon_awake = TimerScriptConfig::UponAwake::Reset;
  else if (v == "restart")
    config.upon_awake = TimerScriptConfig::UponAwake::Restart;
  else
    return why = "expected n/a, reset or restart", false;
  return true;
}

bool parseRangeParam(const std::string& what, const std::string& value, bool positive,
                     TimeRange& range, std::string& why) {
  const auto parsed = TimeRange::parse(value);
  if (!parsed || parsed->low < 0 || (positive && parsed->low <= 0)) {
    why = "expected " + what + (positive ? " > 0" : " >= 0") + " or a range <lo>:<hi> with " +
          (positive ? "0 < lo" : "0 <= lo") + " <= hi";
    return false;
  }
  range = *parsed;
  return true;
}
