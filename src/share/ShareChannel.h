// How a pShare route travels over LCM (docs/pshare.md, "Routes on LCM").
//
// udpm (the default): a point route HOST:PORT is LCM's udpm provider on group 239.255.76.67,
// UDP port PORT, with ttl 0 when HOST is this machine's loopback (the datagram never leaves
// the host) and ttl 1 otherwise (one hop: the local network, as the original's unicast
// reaches). multicast_N is the group 224.1.1.11 (multicast_address) on port base + N, ttl 1.
// tcpq: every route goes through one hub (pShareHub) at a numeric IPv4 address.
//
// Either way the LCM channel is "pshare/<ip>:<port>" of the route (the resolved host, or the
// group), so a listener knows which of its inputs a frame was sent to, and a point frame is
// taken only by the machine whose address it names.
#pragma once

#include <optional>
#include <string>

#include "ShareRoute.h"

struct TransportSettings {
  enum class Kind { Udpm, Tcpq };
  Kind kind = Kind::Udpm;
  std::string point_group = "239.255.76.67";  // udpm group of point routes
  std::string hub = "127.0.0.1:7700";         // tcpq hub, numeric IPv4:port

  // "udpm", "tcpq" (hub 127.0.0.1:7700) or "tcpq://HOST:PORT"; the host is resolved here
  // because LCM 1.3.1's tcpq takes only numeric addresses.
  static std::optional<TransportSettings> parse(const std::string& text,
                                                const HostResolver& resolve, std::string& error);
  std::string text() const;  // "udpm" or "tcpq://IP:PORT"
};

struct LcmEndpoint {
  std::string url;      // lcm_create() provider URL
  std::string channel;  // to publish on, or the regex to subscribe with
};

// The LCM channel of a route: "pshare/<ip>:<port>".
std::string shareChannel(const ShareRoute& route);
// Where frames for `route` are published.
LcmEndpoint sendEndpoint(const ShareRoute& route, const TransportSettings& settings);
// What an input on `route` subscribes to: a point input takes every host's frames for its
// port (the receiver then keeps those naming one of its own addresses).
LcmEndpoint listenEndpoint(const ShareRoute& route, const TransportSettings& settings);
// Splits a channel made by shareChannel(); false for any other channel.
bool parseShareChannel(const std::string& channel, std::string& ip, unsigned& port);
