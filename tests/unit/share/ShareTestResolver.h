// A resolver for unit tests: no DNS. "localhost" is 127.0.0.1, "shore.local" 192.168.1.5,
// dotted addresses are themselves, anything else fails to resolve. testRoute parses a route
// the tests know to be good with it.
#pragma once

#include "ShareRoute.h"

inline HostResolver testResolver() {
  return [](const std::string& host) -> std::optional<std::string> {
    if (host == "localhost") return std::string("127.0.0.1");
    if (host == "shore.local") return std::string("192.168.1.5");
    if (!host.empty() && host.find_first_not_of("0123456789.") == std::string::npos) return host;
    return std::nullopt;
  };
}

inline ShareRoute testRoute(const std::string& text) {
  return *parseRoute(text, {}, testResolver()).route;
}
