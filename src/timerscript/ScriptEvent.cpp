#include "ScriptEvent.h"

#include "MBUtils.h"

namespace {

// The guide writes the same macro as $[X], ${X} and $(X) (the mission files use $(X));
// the value expansion knows $[X] and ${X}, so $(X) is rewritten once here.
std::string bracketMacros(const std::string& value) {
  std::string out = value;
  for (size_t i = out.find("$("); i != std::string::npos; i = out.find("$(", i + 2)) {
    const size_t close = out.find(')', i + 2);
    if (close == std::string::npos) break;
    out[i + 1] = '[';
    out[close] = ']';
  }
  return out;
}

// The original posts "a # b" as "a#b": Echo's val="name=B$[TCOUNT] # bearing_point=..."
// arrives as name=B0#bearing_point=... in its log. White space around each '#' goes.
std::string compactHashes(const std::string& value) {
  std::string out;
  size_t start = 0;
  for (size_t hash = value.find('#'); hash != std::string::npos;
       start = hash + 1, hash = value.find('#', start))
    out += stripBlankEnds(value.substr(start, hash - start)) + "#";
  return start == 0 ? value : out + stripBlankEnds(value.substr(start));
}

bool parseTime(const std::string& text, TimeRange& time, std::string& why) {
  const auto range = TimeRange::parse(text);
  if (!range || range->low < 0) {
    why = "time must be a number >= 0 or a range <lo>:<hi> with 0 <= lo <= hi, got '" + text +
          "'";
    return false;
  }
  time = *range;
  return true;
}

}  // namespace

std::optional<ScriptEvent> ScriptEvent::parse(const std::string& text, std::string& why) {
  ScriptEvent event;
  bool have_val = false;
  for (const std::string& field : parseStringQ(text, ',')) {
    std::string value = field;
    const std::string key = tolower(biteStringX(value, '='));
    if (key == "quit" && value.empty()) {
      event.quit = true;
    } else if (key == "var") {
      event.var = value;
    } else if (key == "val") {
      event.quoted = isQuoted(value);
      event.value = compactHashes(bracketMacros(event.quoted ? stripQuotes(value) : value));
      have_val = true;
    } else if (key == "time") {
      if (!parseTime(value, event.time, why)) return std::nullopt;
    } else if (key == "amt") {
      double amount = 0;
      if (!isNumber(value, false) || !setDoubleOnString(amount, value) || amount < 1 ||
          amount != static_cast<int>(amount)) {
        why = "amt must be a whole number >= 1, got '" + value + "'";
        return std::nullopt;
      }
      event.amount = static_cast<int>(amount);
    } else {
      why = "unknown event field '" + stripBlankEnds(field) +
            "' (expected var=, val=, time=, amt= or quit)";
      return std::nullopt;
    }
  }
  if (event.quit) {
    if (!event.var.empty() || have_val) {
      why = "a quit event takes only time=";
      return std::nullopt;
    }
    return event;
  }
  if (event.var.empty() || strContainsWhite(event.var) || !have_val) {
    why = "expected var=<MOOSVar>, val=<value>[, time=<t>] or quit";
    return std::nullopt;
  }
  return event;
}
