#include "HelmSummary.h"

std::string HelmSummary::journal(
    const std::vector<std::pair<std::string, std::string>>& components) {
  std::string out;
  for (const auto& [key, value] : components) {
    std::string slot = key;
    if (key == "var") slot += "=" + value.substr(0, value.find(':'));
    auto it = m_last.find(slot);
    if (key != "iter" && it != m_last.end() && it->second == value) continue;
    m_last[slot] = value;
    if (!out.empty()) out += ",";
    out += key + "=" + value;
  }
  return out;
}
