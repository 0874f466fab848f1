#include "MissionEvents.h"

#include <map>

std::vector<MissionEvent> missionEvents(const RunLog& log, const NamePatternList& vars,
                                        const EventWindow& window) {
  std::vector<MissionEvent> out;
  std::map<std::string, std::string> last;
  for (const LogPost& p : log.posts()) {
    if (p.time > window.end) break;
    if (!vars.matchesName(p.var)) continue;
    auto it = last.find(p.var);
    const bool changed = it == last.end() || it->second != p.value;
    last[p.var] = p.value;
    if (changed && p.time >= window.align) out.push_back({p.time - window.align, p.var, p.value});
  }
  return out;
}
