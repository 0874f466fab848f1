#include "TurnSchedule.h"

#include "MBUtils.h"

bool TurnSchedule::addSpec(const std::string& spec, std::string& why) {
  Spec s;
  for (const auto& part : parseString(spec, ',')) {
    std::string value = part;
    const std::string key = tolower(biteStringX(value, '='));
    double number = 0;
    auto num = [&](std::optional<double>& into, bool positive_only) {
      if (!setDoubleOnString(number, value) || number < 0 || (positive_only && number == 0)) {
        why = key + " expects a " + (positive_only ? "positive" : "non-negative") + " number";
        return false;
      }
      into = number;
      return true;
    };
    if (key == "spd" || key == "speed") {
      if (!num(s.speed, false)) return false;
    } else if (key == "mhdg" || key == "mod_hdg") {
      if (!num(s.mod_hdg, true)) return false;
    } else if (key == "fix" || key == "fix_turn") {
      if (!num(s.fix, false)) return false;
    } else if (key == "timeout") {
      if (!num(s.timeout, true)) return false;
    } else if (key == "turn" || key == "turn_dir") {
      const std::string dir = tolower(value);
      if (dir != "port" && dir != "star" && dir != "starboard") {
        why = "turn expects port or star";
        return false;
      }
      s.port = dir == "port";
    } else if (key == "flag") {
      auto flag = VarDataPair::parseFlag(value);
      if (!flag) {
        why = "flag expects VAR=value";
        return false;
      }
      flag->key = "repeatable";  // every turn's completion is news
      s.flags.push_back(*flag);
    } else {
      why = "unknown turn element '" + key + "'";
      return false;
    }
  }
  m_specs.push_back(s);
  return true;
}

std::optional<Turn> TurnSchedule::next(const TurnDefaults& d) {
  const size_t count = m_specs.empty() ? 1 : m_specs.size();
  if (m_index >= count) {
    if (m_pass >= m_repeat) return std::nullopt;
    ++m_pass;
    m_index = 0;
  }
  const Spec s = m_specs.empty() ? Spec{} : m_specs[m_index];
  ++m_index;
  return Turn{s.fix.value_or(d.fix),     s.mod_hdg.value_or(d.mod_hdg), s.port.value_or(d.port),
              s.speed.value_or(d.speed), s.timeout.value_or(d.timeout), s.flags};
}
