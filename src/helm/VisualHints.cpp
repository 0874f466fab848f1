#include "VisualHints.h"

#include "MBUtils.h"

bool VisualHints::set(const std::string& spec) {
  std::vector<std::pair<std::string, std::string>> parsed;
  for (const auto& item : parseString(spec, ',')) {
    std::string value = item;
    const std::string name = tolower(biteStringX(value, '='));
    if (item.find('=') == std::string::npos || name.empty() || value.empty()) return false;
    parsed.emplace_back(name, value);
  }
  m_hints.insert(m_hints.end(), parsed.begin(), parsed.end());
  return true;
}

void VisualHints::apply(XYObject& obj, const std::string& prefix) const {
  for (const auto& [name, value] : m_hints) {
    if (!strBegins(name, prefix)) continue;
    std::string param = name.substr(prefix.size());
    if (!prefix.empty() && param == "color") param = "vertex_color";
    if (!prefix.empty() && param == "lcolor") param = "label_color";
    obj.set_param(param, value);  // false for names this object does not have: skipped
  }
}

std::string VisualHints::get(const std::string& name) const {
  std::string value;
  for (const auto& [n, v] : m_hints)
    if (n == tolower(name)) value = v;
  return value;
}
