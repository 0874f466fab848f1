#include "EchoCycle.h"

#include <algorithm>
#include <map>

namespace {

struct Search {
  std::multimap<std::string, std::string> next;
  std::map<std::string, int> state;  // 0 unseen, 1 on the current path, 2 done
  std::vector<std::string> path;

  std::optional<std::vector<std::string>> visit(const std::string& var) {
    state[var] = 1;
    path.push_back(var);
    auto [begin, end] = next.equal_range(var);
    for (auto it = begin; it != end; ++it) {
      const std::string& to = it->second;
      if (state[to] == 1) {
        std::vector<std::string> cycle(std::find(path.begin(), path.end(), to), path.end());
        cycle.push_back(to);
        return cycle;
      }
      if (state[to] == 0)
        if (auto found = visit(to)) return found;
    }
    path.pop_back();
    state[var] = 2;
    return std::nullopt;
  }
};

}  // namespace

std::optional<std::vector<std::string>> findEchoCycle(
    const std::vector<std::pair<std::string, std::string>>& edges) {
  Search s;
  for (const auto& [from, to] : edges) s.next.emplace(from, to);
  for (const auto& [from, to] : edges)
    if (s.state[from] == 0)
      if (auto found = s.visit(from)) return found;
  return std::nullopt;
}
