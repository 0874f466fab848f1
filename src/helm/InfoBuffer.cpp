#include "InfoBuffer.h"

void InfoBuffer::setValue(const std::string& var, double value) {
  Entry& e = m_entries[var];
  if (e.is_string) e.sdeltas.clear();
  e.is_string = false;
  e.dval = value;
  e.sval.clear();
  e.time = m_curr_time;
  e.ddeltas.push_back(value);
}

void InfoBuffer::setValue(const std::string& var, const std::string& value) {
  Entry& e = m_entries[var];
  if (!e.is_string) e.ddeltas.clear();
  e.is_string = true;
  e.sval = value;
  e.dval = 0;
  e.time = m_curr_time;
  e.sdeltas.push_back(value);
}

void InfoBuffer::clearDeltaVectors() {
  for (auto& [name, e] : m_entries) {
    e.ddeltas.clear();
    e.sdeltas.clear();
  }
}

double InfoBuffer::dQuery(const std::string& var, bool& ok) const {
  auto it = m_entries.find(var);
  ok = it != m_entries.end() && !it->second.is_string;
  return ok ? it->second.dval : 0.0;
}

std::string InfoBuffer::sQuery(const std::string& var, bool& ok) const {
  auto it = m_entries.find(var);
  ok = it != m_entries.end() && it->second.is_string;
  return ok ? it->second.sval : std::string();
}

double InfoBuffer::tQuery(const std::string& var) const {
  auto it = m_entries.find(var);
  if (it == m_entries.end()) return -1;
  return m_curr_time - it->second.time;
}

std::vector<double> InfoBuffer::dQueryDeltas(const std::string& var, bool& ok) const {
  auto it = m_entries.find(var);
  ok = it != m_entries.end() && !it->second.is_string;
  return ok ? it->second.ddeltas : std::vector<double>();
}

std::vector<std::string> InfoBuffer::sQueryDeltas(const std::string& var, bool& ok) const {
  auto it = m_entries.find(var);
  ok = it != m_entries.end() && it->second.is_string;
  return ok ? it->second.sdeltas : std::vector<std::string>();
}

std::optional<LogicValue> InfoBuffer::lookup(const std::string& var) const {
  auto it = m_entries.find(var);
  if (it == m_entries.end()) return std::nullopt;
  if (it->second.is_string) return LogicValue(it->second.sval);
  return LogicValue(it->second.dval);
}
