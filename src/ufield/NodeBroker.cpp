#include "NodeBroker.h"

#include "MBUtils.h"
#include "PShareRoutes.h"

NodeBroker::NodeBroker(NodeBrokerConfig config) : config_(std::move(config)) {
  const std::vector<std::string> routes = config_.try_routes;
  config_.try_routes.clear();
  for (const std::string& r : routes) addTryHost(r);
}

void NodeBroker::handleHostInfo(const std::string& spec) {
  HostRecord r = HostRecord::parse(spec);
  if (!r.complete()) {
    ++host_bad_;
    return;
  }
  ++host_ok_;
  if (!host_valid_ || !r.sameHost(host_)) ++host_changes_;
  host_ = r;
  host_valid_ = true;
}

bool NodeBroker::handleAck(const std::string& spec) {
  const HostRecord ack = HostRecord::parse(spec);
  const bool key_ok = config_.keyword.empty() || ack.key == config_.keyword;
  const bool status_ok = ack.status.empty() || ack.status == "ok";
  if (ack.community.empty() || ack.pshare_iroutes.empty() || !key_ok || !status_ok ||
      !sameTimeWarp(ack.timewarp, config_.time_warp)) {
    ++bad_acks_;
    return false;
  }
  const std::string route = routesTowardPeer(ack.pshare_iroutes, ack.hostip);
  for (TryHost& t : try_hosts_) {
    if (try_hosts_.size() == 1 || t.route == route || t.route == ack.pshare_iroutes) {
      ++t.acks;
      t.shore_community = ack.community;
      t.shore_ip = ack.hostip;
      t.shore_warp = ack.timewarp;
    }
  }
  Shore& shore = shores_[ack.community];
  if (shore.bridged && shore.route != route) shore.bridged = false;  // it moved: bridge again
  shore.record = ack;
  shore.route = route;
  return true;
}

bool NodeBroker::addTryHost(const std::string& spec) {
  std::string route = removeWhite(spec);
  if (strBegins(tolower(route), "pshare_route=")) route = route.substr(13);
  if (route.empty()) return false;
  for (const TryHost& t : try_hosts_)
    if (t.route == route) return false;
  TryHost t;
  t.route = route;
  try_hosts_.push_back(t);
  config_.try_routes.push_back(route);
  return true;
}

bool NodeBroker::anyPingSent() const {
  for (const TryHost& t : try_hosts_)
    if (t.pings_sent > 0) return true;
  return false;
}

bool NodeBroker::anyShoreBridged() const {
  for (const auto& [name, s] : shores_)
    if (s.bridged) return true;
  return false;
}

std::string NodeBroker::pshareVars() const {
  std::string out;
  for (const BridgeSpec& b : config_.bridges) out += (out.empty() ? "" : ",") + b.alias;
  return out;
}

Postings NodeBroker::iterate(double now) {
  Postings out;
  if (!host_valid_) return out;
  const bool connected = !shores_.empty();
  const double interval = connected ? kConnectedPingInterval : kSearchPingInterval;

  HostRecord ping = host_;
  ping.time = doubleToString(now, 2);
  ping.key = config_.keyword.empty() ? "0" : config_.keyword;
  for (size_t i = 0; i < try_hosts_.size(); ++i) {
    TryHost& t = try_hosts_[i];
    const std::string ping_var = "NODE_BROKER_PING_" + uintToString(i);
    // The ping goes out only after its share was requested on an earlier iteration, so
    // pShare has the route when the value arrives.
    const bool share_ready = t.share_requested;
    if (!connected || !t.share_requested) {
      out.push_back(
          Posting::text("PSHARE_CMD", pshareOutputCommand(ping_var, "NODE_BROKER_PING", t.route)));
      ++pshare_cmds_;
      t.share_requested = true;
    }
    if (share_ready && (t.last_ping < 0 || now - t.last_ping >= interval)) {
      out.push_back(Posting::text(ping_var, ping.pingSpec()));
      ++t.pings_sent;
      t.last_ping = now;
    }
  }

  bool first_vars_posted = false;
  for (auto& [name, shore] : shores_) {
    if (shore.bridged) continue;
    if (!first_vars_posted) out.push_back(Posting::text("NODE_PSHARE_VARS", pshareVars()));
    first_vars_posted = true;
    for (const BridgeSpec& b : config_.bridges) {
      out.push_back(Posting::text("PSHARE_CMD", pshareOutputCommand(b.src, b.alias, shore.route)));
      ++pshare_cmds_;
    }
    shore.bridged = true;
  }
  if (!first_vars_posted && anyShoreBridged())
    out.push_back(Posting::text("NODE_PSHARE_VARS", pshareVars()));
  return out;
}
