#include "HostIPDetector.h"

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <net/if.h>
#include <netinet/in.h>

#include <algorithm>

#include "MBUtils.h"

namespace {
enum class Kind { Ethernet = 0, Wifi = 1, Usb = 2, Other = 3 };

Kind kindOf(const std::string& name) {
  const std::string n = tolower(name);
  if (strBegins(n, "eth") || strBegins(n, "en")) return Kind::Ethernet;
  if (strBegins(n, "wl") || strBegins(n, "wifi")) return Kind::Wifi;
  if (strBegins(n, "usb")) return Kind::Usb;
  return Kind::Other;
}

bool preferred(const NetInterface& i, const std::string& prefer) {
  if (prefer.empty()) return false;
  if (MOOSStrCmp(i.name, prefer)) return true;
  return MOOSStrCmp(prefer, "wifi") && kindOf(i.name) == Kind::Wifi;
}
}  // namespace

std::string interfaceLabel(const std::string& name) {
  switch (kindOf(name)) {
    case Kind::Ethernet:
      return "LINUX_ETHERNET";
    case Kind::Wifi:
      return "LINUX_WIFI";
    case Kind::Usb:
      return "LINUX_USB";
    case Kind::Other:
      break;
  }
  return "LINUX_" + toupper(name);
}

std::vector<NetInterface> systemInterfaces() {
  std::vector<NetInterface> out;
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) return out;
  for (ifaddrs* a = list; a; a = a->ifa_next) {
    if (!a->ifa_addr || a->ifa_addr->sa_family != AF_INET) continue;
    if ((a->ifa_flags & IFF_UP) == 0 || (a->ifa_flags & IFF_LOOPBACK) != 0) continue;
    char buf[INET_ADDRSTRLEN] = {};
    const auto* sin = reinterpret_cast<const sockaddr_in*>(a->ifa_addr);
    if (inet_ntop(AF_INET, &sin->sin_addr, buf, sizeof(buf))) out.push_back({a->ifa_name, buf});
  }
  freeifaddrs(list);
  return out;
}

HostIPResult chooseHostIP(const std::vector<NetInterface>& interfaces, const HostIPOptions& opts) {
  HostIPResult r;
  if (!opts.force_hostip.empty()) {
    r.ip = opts.force_hostip;
    r.all = {r.ip};
    r.verbose = "USER_HARD_CONFIGURED=" + r.ip;
    r.forced = true;
    return r;
  }
  std::vector<NetInterface> sorted;
  for (const NetInterface& i : interfaces)
    if (!i.ipv4.empty() && !strBegins(i.ipv4, "127.")) sorted.push_back(i);
  std::stable_sort(sorted.begin(), sorted.end(), [&](const NetInterface& a, const NetInterface& b) {
    const bool pa = preferred(a, opts.prefer_interface);
    const bool pb = preferred(b, opts.prefer_interface);
    if (pa != pb) return pa;
    return kindOf(a.name) < kindOf(b.name);
  });
  for (const NetInterface& i : sorted) {
    if (std::find(r.all.begin(), r.all.end(), i.ipv4) != r.all.end()) continue;
    r.all.push_back(i.ipv4);
    r.verbose += (r.verbose.empty() ? "" : ",") + interfaceLabel(i.name) + "=" + i.ipv4;
  }
  if (r.all.empty()) {
    r.ip = opts.default_hostip;
    r.all = {r.ip};
    r.verbose = "DEFAULT_HOSTIP=" + r.ip;
    r.defaulted = true;
    return r;
  }
  r.ip = r.all.front();
  return r;
}
