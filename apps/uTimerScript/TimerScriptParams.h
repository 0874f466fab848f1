// Parsers for the uTimerScript parameters whose values are more than a bool or a name
// (reset_time, reset_max, upon_awake, time ranges). Each returns false with `why` naming
// the accepted forms, which the app turns into a configuration warning.
#pragma once

#include <string>

#include "TimerScript.h"

bool parseResetTime(const std::string& value, TimerScriptConfig& config, std::string& why);
bool parseResetMax(const std::string& value, TimerScriptConfig& config, std::string& why);
bool parseUponAwake(const std::string& value, TimerScriptConfig& config, std::string& why);
// `what` names the parameter in the message; `positive` excludes 0 (time_warp's (0,inf]).
bool parseRangeParam(const std::string& what, const std::string& value, bool positive,
                     TimeRange& range, std::string& why);
