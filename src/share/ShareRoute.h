// A place pShare sends to or listens on, written as users write it in a mission file
// (essentials.md §5.3-5.5): `HOST:PORT` (a point route) or `multicast_N` (channel N of the
// multicast group). How a route travels over LCM is ShareChannel's business.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

// The multicast channels: channel N is the group address on UDP port base + N.
struct MulticastSettings {
  std::string address = "224.1.1.11";
  unsigned base_port = 24460;
};

// Turns a host name into a dotted IPv4 address; nothing when it cannot.
using HostResolver = std::function<std::optional<std::string>(const std::string& host)>;
// The system's resolver (getaddrinfo, IPv4 only; numeric addresses are taken as they are).
HostResolver systemResolver();

struct ShareRoute {
  enum class Kind { Point, Multicast };
  Kind kind = Kind::Point;
  std::string host;      // as written ("localhost"); the group address for multicast
  std::string ip;        // dotted IPv4: the resolved host, or the group address
  uint16_t port = 0;     // as written; base + N for multicast
  unsigned channel = 0;  // N of multicast_N

  bool isMulticast() const { return kind == Kind::Multicast; }
  // The host is this machine's loopback (127.0.0.0/8): traffic never needs to leave it.
  bool isLoopback() const;
  // As users write it: "localhost:9201" or "multicast_8".
  std::string text() const;
  // As the original's summaries show it: "localhost:9201" or "224.1.1.11:24468:multicast_8".
  std::string summaryText() const;

  bool operator==(const ShareRoute& o) const {
    return kind == o.kind && ip == o.ip && port == o.port && channel == o.channel;
  }
};

struct RouteParse {
  std::optional<ShareRoute> route;
  std::string error;  // the original's wording when route is empty
};

// One route item: `HOST:PORT` or `multicast_N` (white space already removed). Host names are
// resolved now, as the original does when a route is created.
RouteParse parseRoute(const std::string& item, const MulticastSettings& multicast,
                      const HostResolver& resolve);

// True for a dotted IPv4 address in 127.0.0.0/8.
bool isLoopbackAddress(const std::string& ip);
