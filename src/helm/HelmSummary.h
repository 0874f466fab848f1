// IVPHELM_SUMMARY, journal style: each summary carries only the components that changed
// since the previous one (guide §5.6), unless a full one was requested (IVPHELM_REJOURNAL).
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

class HelmSummary {
 public:
  // Components in posting order, e.g. {"iter","66"}, {"var","speed:3.0"}, ...; the
  // "iter" component is always included. Repeated keys (var=) are tracked per value
  // prefix up to ':' so each decision variable journals separately.
  std::string journal(const std::vector<std::pair<std::string, std::string>>& components);
  void requestFull() { m_last.clear(); }

 private:
  std::map<std::string, std::string> m_last;
};
