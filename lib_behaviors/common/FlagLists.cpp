#include "FlagLists.h"

#include "MBUtils.h"

FlagLists::FlagLists(const std::vector<std::string>& names) {
  for (const auto& name : names) m_lists[name];
}

std::optional<bool> FlagLists::add(const std::string& param, const std::string& value) {
  const std::string p = tolower(stripBlankEnds(param));
  for (auto& [name, flags] : m_lists) {
    if (p != name && p != findReplace(name, "_flag", "flag")) continue;
    auto flag = VarDataPair::parseFlag(value);
    if (!flag) return false;
    flag->key = "repeatable";
    flags.push_back(*flag);
    return true;
  }
  return std::nullopt;
}

const std::vector<VarDataPair>& FlagLists::operator[](const std::string& name) const {
  static const std::vector<VarDataPair> kNone;
  auto it = m_lists.find(name);
  return it == m_lists.end() ? kNone : it->second;
}
