#include "ShoreBroker.h"

#include <algorithm>

#include "MBUtils.h"
#include "PShareRoutes.h"

namespace {
std::string joinSet(const std::set<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ",") + n;
  return out;
}
}  // namespace

ShoreBroker::ShoreBroker(ShoreBrokerConfig config) : config_(std::move(config)) {
  // Each node acks back through its own share; the original lists it among the bridges.
  appendUniqueBridges(config_.bridges, {{"NODE_BROKER_ACK_$V", "NODE_BROKER_ACK"}});
  config_.listed_bridge_srcs.insert("NODE_BROKER_ACK_$V");
}

void ShoreBroker::handleHostInfo(const std::string& spec) {
  ++host_infos_;
  HostRecord r = HostRecord::parse(spec);
  if (!r.complete()) return;
  host_ = r;
  host_valid_ = true;
  std::vector<std::pair<std::string, double>> early;
  early.swap(early_pings_);
  for (const auto& [ping_spec, when] : early) {
    --pings_;  // counted when it came
    handlePing(ping_spec, when);
  }
}

ShoreBroker::VNode* ShoreBroker::findNode(const std::string& name) {
  for (VNode& n : nodes_)
    if (n.name == name) return &n;
  return nullptr;
}

bool ShoreBroker::handlePing(const std::string& spec, double now) {
  ++pings_;
  const HostRecord ping = HostRecord::parse(spec);
  std::string why;
  if (!host_valid_) {
    why = "no valid PHI_HOST_INFO of this shore yet";
    auto same = std::find_if(early_pings_.begin(), early_pings_.end(), [&](const auto& e) {
      return HostRecord::parse(e.first).community == ping.community;
    });
    if (same == early_pings_.end())
      early_pings_.emplace_back(spec, now);
    else
      *same = {spec, now};
  } else if (!ping.complete())
    why = "incomplete ping: " + spec;
  else if (!sameTimeWarp(ping.timewarp, config_.time_warp))
    why = "time warp " + ping.timewarp + " differs from " + doubleToStringX(config_.time_warp, 6);
  else if (!config_.keyword.empty() && ping.key != config_.keyword)
    why = "keyword mismatch";
  else if (ping.community == host_.community)
    why = "ping from this community itself";
  if (!why.empty()) {
    last_rejection_ =
        "Ping from " + (ping.community.empty() ? "?" : ping.community) + " rejected: " + why;
    std::string& prev = rejections_[ping.community];
    if (prev != why) events_.push_back(last_rejection_);
    prev = why;
    return false;
  }
  rejections_.erase(ping.community);
  const std::string route = routesTowardPeer(ping.pshare_iroutes, ping.hostip);
  VNode* node = findNode(ping.community);
  if (!node) {
    VNode n;
    n.name = ping.community;
    n.index = static_cast<unsigned>(nodes_.size() + 1);
    nodes_.push_back(n);
    node = &nodes_.back();
    events_.push_back("New node discovered: " + ping.community);
  } else if (node->route != route) {
    node->needs_bridging = true;  // the node moved: bridge to its new routes
    events_.push_back("Node " + ping.community + " now at " + route);
  }
  node->record = ping;
  node->route = route;
  ++node->pings;
  node->last_ping = now;
  double sent = 0;
  node->skew = setDoubleOnString(sent, ping.time) ? now - sent : 0;
  return true;
}

void ShoreBroker::handleOutputSummary(const std::string& summary) {
  summary_.parse(summary);
  ++summaries_;
}

std::string ShoreBroker::ackSpec(unsigned iteration) const {
  HostRecord ack = host_;
  ack.status = "ok";
  ack.key = config_.keyword.empty() ? "0" : config_.keyword;
  ack.id = uintToString(iteration > 0 ? iteration - 1 : 0);
  return ack.ackSpec();
}

void ShoreBroker::bridgeNode(VNode& node, Postings& out) {
  node.shares.clear();
  for (const BridgeSpec& b : config_.bridges) {
    const std::string src = expandBridgeSrc(b.src, node.name, node.index);
    out.push_back(Posting::text("PSHARE_CMD", pshareOutputCommand(src, b.alias, node.route)));
    ++pshare_cmds_;
    node.shares.push_back({src, b.alias, summaries_, 1});
    bridge_vars_.insert(src);
    if (config_.listed_bridge_srcs.count(b.src)) bridge_vars_.insert(b.src);
  }
  node.needs_bridging = false;
}

void ShoreBroker::checkShares(Postings& out) {
  if (summaries_ == 0) return;  // no pShare summary seen: nothing to compare with
  for (VNode& node : nodes_) {
    for (Share& s : node.shares) {
      if (summaries_ < s.summaries_at_request + 2 || s.requests >= kMaxShareRequests) continue;
      if (summary_.contains(s.src, s.dest, node.route)) continue;
      out.push_back(Posting::text("PSHARE_CMD", pshareOutputCommand(s.src, s.dest, node.route)));
      ++pshare_cmds_;
      ++s.requests;
      s.summaries_at_request = summaries_;
    }
  }
}

Postings ShoreBroker::iterate(double now, unsigned iteration) {
  Postings out;
  if (!started_) {
    out.push_back(Posting::text("UFSB_QBRIDGE_VARS", joinSet(config_.qbridge_names)));
    out.push_back(Posting::number("UFSB_NODE_COUNT", 0));
    last_count_post_ = now;
    started_ = true;
  }
  const size_t vars_before = bridge_vars_.size();
  for (VNode& node : nodes_)
    if (node.needs_bridging) bridgeNode(node, out);
  if (bridge_vars_.size() != vars_before)
    out.push_back(Posting::text("UFSB_BRIDGE_VARS", joinSet(bridge_vars_)));
  checkShares(out);

  if (host_valid_) {
    for (const VNode& node : nodes_) {
      if (now - node.last_ping >= kAckWindow) continue;
      out.push_back(Posting::text("NODE_BROKER_ACK_" + toupper(node.name), ackSpec(iteration)));
      out.push_back(Posting::text("NODE_BROKER_VACK", node.name));
      ++acks_;
    }
  }

  if (nodes_.size() != last_count_ || now - last_count_post_ >= kNodeCountInterval) {
    out.push_back(Posting::number("UFSB_NODE_COUNT", static_cast<double>(nodes_.size())));
    last_count_ = nodes_.size();
    last_count_post_ = now;
  }

  if (host_valid_ && !config_.try_vnode_routes.empty() &&
      (last_try_vnode_ < 0 || now - last_try_vnode_ >= kTryVNodeInterval)) {
    for (const std::string& route : config_.try_vnode_routes) {
      out.push_back(Posting::text("PSHARE_CMD",
                                  pshareOutputCommand("TRY_SHORE_HOST", "TRY_SHORE_HOST", route)));
      ++pshare_cmds_;
    }
    const std::string mine = routesTowardPeer(host_.pshare_iroutes, host_.hostip);
    out.push_back(Posting::text("TRY_SHORE_HOST", "pshare_route=" + mine));
    last_try_vnode_ = now;
  }
  return out;
}

std::vector<std::string> ShoreBroker::takeEvents() {
  std::vector<std::string> e;
  e.swap(events_);
  return e;
}

std::vector<std::string> ShoreBroker::staleNodes(double now) const {
  std::vector<std::string> stale;
  for (const VNode& n : nodes_)
    if (now - n.last_ping > kStaleTime) stale.push_back(n.name);
  return stale;
}
