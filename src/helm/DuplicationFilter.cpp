#include "DuplicationFilter.h"

bool DuplicationFilter::pass(const std::string& behavior, const VarDataPair& post) {
  if (post.key == "repeatable") return true;
  // '\n' cannot occur in a behavior or variable name, so the parts cannot run together.
  const std::string key = behavior + '\n' + post.var + '\n' + post.key;
  // The type tag keeps the string "1" and the number 1 apart, as the two separate maps of
  // the original do.
  const std::string value = (post.is_string ? "s:" : "d:") + post.valueText();
  auto it = m_last.find(key);
  if (it != m_last.end() && it->second == value) return false;
  m_last[key] = value;
  return true;
}
