#include "LocalAddresses.h"

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <netinet/in.h>

#include "ShareRoute.h"

namespace {
constexpr auto kRefresh = std::chrono::seconds(5);
}

void LocalAddresses::refresh() {
  addresses_.clear();
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) return;
  for (ifaddrs* a = list; a; a = a->ifa_next) {
    if (!a->ifa_addr || a->ifa_addr->sa_family != AF_INET) continue;
    char text[INET_ADDRSTRLEN] = {};
    inet_ntop(AF_INET, &reinterpret_cast<const sockaddr_in*>(a->ifa_addr)->sin_addr, text,
              sizeof text);
    addresses_.insert(text);
  }
  freeifaddrs(list);
}

bool LocalAddresses::isLocal(const std::string& ip) {
  if (isLoopbackAddress(ip)) return true;
  std::lock_guard<std::mutex> lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  if (!read_ || now - read_at_ > kRefresh) {
    refresh();
    read_ = true;
    read_at_ = now;
  }
  return addresses_.count(ip) != 0;
}
