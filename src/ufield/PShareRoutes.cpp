#include "PShareRoutes.h"

#include <vector>

#include "MBUtils.h"

namespace {
bool isLoopbackHost(const std::string& host) {
  const std::string h = tolower(host);
  return h.empty() || h == "localhost" || strBegins(h, "127.");
}

std::string joinRoutes(const std::vector<std::string>& routes) {
  std::string out;
  for (const std::string& r : routes) out += (out.empty() ? "" : "&") + r;
  return out;
}
}  // namespace

std::string iroutesFromInputSummary(const std::string& summary) {
  std::vector<std::string> routes;
  for (const std::string& raw : parseString(summary, ',')) {
    std::string item = removeWhite(raw);
    if (item.empty()) continue;
    // A multicast listener is summarised as ADDR:PORT:multicast_N; peers name it multicast_N.
    const size_t m = item.find("multicast_");
    if (m != std::string::npos) item = item.substr(m);
    routes.push_back(item);
  }
  return joinRoutes(routes);
}

std::string routesTowardPeer(const std::string& iroutes, const std::string& peer_hostip) {
  std::vector<std::string> routes;
  for (const std::string& raw : parseString(iroutes, '&')) {
    std::string route = removeWhite(raw);
    if (route.empty()) continue;
    const size_t colon = route.find(':');
    if (colon != std::string::npos && !strBegins(route, "multicast_") &&
        isLoopbackHost(route.substr(0, colon)) && !isLoopbackHost(peer_hostip))
      route = peer_hostip + route.substr(colon);
    routes.push_back(route);
  }
  return joinRoutes(routes);
}

std::string pshareOutputCommand(const std::string& src, const std::string& dest,
                                const std::string& route) {
  return "cmd=output,src_name=" + src + ",dest_name=" + dest + ",route=" + route;
}

std::string firstRoutePort(const std::string& iroutes) {
  for (const std::string& raw : parseString(iroutes, '&')) {
    const std::string route = removeWhite(raw);
    const size_t colon = route.rfind(':');
    if (colon != std::string::npos && !strBegins(route, "multicast_"))
      return route.substr(colon + 1);
  }
  return "";
}
