#include "InputTable.h"

#include <algorithm>

#include "WildcardMatch.h"

bool InputRoute::admits(const std::string& name) const {
  if (white_list.empty()) return true;
  return std::any_of(white_list.begin(), white_list.end(),
                     [&](const std::string& p) { return wildcardMatch(p, name); });
}

std::string InputTable::add(const ShareRoute& route, const std::vector<std::string>& white_list) {
  for (const InputRoute& r : routes_) {
    const bool same = route.isMulticast() ? r.route.isMulticast() && r.route.port == route.port
                                          : !r.route.isMulticast() && r.route.port == route.port;
    if (same) return "Error ::Listener already listening on " + route.summaryText();
  }
  routes_.push_back({route, white_list});
  return "";
}

const InputRoute* InputTable::find(const std::string& ip, unsigned port, bool local) const {
  for (const InputRoute& r : routes_) {
    if (r.route.port != port) continue;
    if (r.route.isMulticast() ? r.route.ip == ip : local) return &r;
  }
  return nullptr;
}

std::string InputTable::summary() const {
  std::vector<const InputRoute*> sorted;
  for (const InputRoute& r : routes_) sorted.push_back(&r);
  std::sort(sorted.begin(), sorted.end(), [](const InputRoute* a, const InputRoute* b) {
    if (a->route.host != b->route.host) return a->route.host < b->route.host;
    return a->route.port < b->route.port;
  });
  std::string out;
  for (const InputRoute* r : sorted) {
    if (!out.empty()) out += ",";
    out += r->route.summaryText();
  }
  return out;
}

std::string InputTable::describe() const {
  std::string out = "Listening on:\n";
  for (const InputRoute& r : routes_) {
    out += "  " + r.route.summaryText();
    if (!r.white_list.empty()) {
      out += "  white_list=";
      for (size_t i = 0; i < r.white_list.size(); ++i) out += (i ? " & " : "") + r.white_list[i];
    }
    out += "\n";
  }
  return out;
}
