// One configured `event` line of a timer script (guide 48.2.1, 48.3.4):
//   event = var=<MOOSVar>, val=<value>, [time=<t>|<lo>:<hi>], [amt=<n>]
//   event = quit [, time=<t>]
#pragma once

#include <optional>
#include <string>

#include "TimeRange.h"

struct ScriptEvent {
  std::string var;
  std::string value;    // quotes removed; $(X) macros rewritten as $[X]
  bool quoted = false;  // double quotes force a string even if the value is numeric
  TimeRange time;       // script seconds after the (re)start, before the start delay
  bool quit = false;    // post EXITED_NORMALLY and end the app
  int amount = 1;       // amt=: the event stands for this many identical entries

  // nullopt with `why` naming what was expected. Keywords are case-insensitive, the
  // variable and value are not.
  static std::optional<ScriptEvent> parse(const std::string& text, std::string& why);
};
