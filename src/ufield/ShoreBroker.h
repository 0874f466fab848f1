// The shoreside of the uField handshake (users guide ch. 94), free of MOOS.
//
// A NODE_BROKER_PING from a node with the shore's time warp (and keyword, if one is set) makes
// the node known. For each new node the broker asks pShare, once, for every bridge (with
// $V/$v/$N expanded for that node) plus NODE_BROKER_ACK_<VNAME> -> NODE_BROKER_ACK, all to
// the node's input routes. While a node's last ping is under 10 s old it gets an ack each
// iteration. UFSB_NODE_COUNT goes out when it changes and every 30 s. Shares that pShare's
// PSHARE_OUTPUT_SUMMARY still lacks two summaries after they were asked for are asked for
// again (at most kMaxShareRequests times), which covers a pShare that started late or
// restarted. Every 30 s each try_vnode route is offered this shore (TRY_SHORE_HOST).
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "BridgeSpec.h"
#include "HostRecord.h"
#include "PShareOutputSummary.h"
#include "Posting.h"

struct ShoreBrokerConfig {
  std::vector<BridgeSpec> bridges;            // in the order they are requested
  std::set<std::string> qbridge_names;        // UFSB_QBRIDGE_VARS
  std::set<std::string> listed_bridge_srcs;   // `bridge` srcs listed as written in
                                              // UFSB_BRIDGE_VARS (macros unexpanded)
  std::vector<std::string> try_vnode_routes;  // try_vnode
  std::string keyword;                        // "" = none
  double time_warp = 1;
};

class ShoreBroker {
 public:
  static constexpr double kAckWindow = 10;          // s after a ping during which acks go out
  static constexpr double kStaleTime = 20;          // s without a ping: a node is stale
  static constexpr double kNodeCountInterval = 30;  // s
  static constexpr double kTryVNodeInterval = 30;   // s
  static constexpr unsigned kMaxShareRequests = 3;

  struct Share {
    std::string src;
    std::string dest;
    unsigned summaries_at_request = 0;
    unsigned requests = 1;
  };
  struct VNode {
    std::string name;
    HostRecord record;
    std::string route;  // where this shore's bridges to the node go
    unsigned index = 0;
    unsigned pings = 0;
    double last_ping = 0;
    double skew = 0;
    bool needs_bridging = true;
    std::vector<Share> shares;
  };

  explicit ShoreBroker(ShoreBrokerConfig config);

  void handleHostInfo(const std::string& spec);
  // Records the ping; false if rejected (reason in lastRejection()).
  bool handlePing(const std::string& spec, double now);
  void handleOutputSummary(const std::string& summary);

  // `iteration` numbers the app's iterations from 1; acks carry id = iteration - 1.
  Postings iterate(double now, unsigned iteration);

  // Events since the last call ("New node discovered: gilda").
  std::vector<std::string> takeEvents();
  std::vector<std::string> staleNodes(double now) const;

  const ShoreBrokerConfig& config() const { return config_; }
  const HostRecord& host() const { return host_; }
  bool hostValid() const { return host_valid_; }
  const std::vector<VNode>& nodes() const { return nodes_; }
  unsigned hostInfoReceived() const { return host_infos_; }
  unsigned pingsReceived() const { return pings_; }
  unsigned acksPosted() const { return acks_; }
  unsigned pshareCmdsPosted() const { return pshare_cmds_; }
  const std::string& lastRejection() const { return last_rejection_; }

 private:
  VNode* findNode(const std::string& name);
  void bridgeNode(VNode& node, Postings& out);
  void checkShares(Postings& out);
  std::string ackSpec(unsigned iteration) const;

  ShoreBrokerConfig config_;
  HostRecord host_;
  bool host_valid_ = false;
  std::vector<VNode> nodes_;  // in order of discovery
  // Pings that came before this shore's own host information, in order of arrival (the
  // latest of each community), handled once it comes: a node's $N follows its first ping,
  // not the race between pHostInfo and the vehicles.
  std::vector<std::pair<std::string, double>> early_pings_;
  std::set<std::string> bridge_vars_;
  PShareOutputSummary summary_;
  unsigned summaries_ = 0;
  unsigned host_infos_ = 0;
  unsigned pings_ = 0;
  unsigned acks_ = 0;
  unsigned pshare_cmds_ = 0;
  bool started_ = false;
  double last_count_post_ = 0;
  size_t last_count_ = 0;
  double last_try_vnode_ = -1;
  std::string last_rejection_;
  std::map<std::string, std::string> rejections_;  // last reason per community
  std::vector<std::string> events_;
};
