// The vehicle side of the uField handshake (users guide ch. 93), free of MOOS.
//
// Once pHostInfo's PHI_HOST_INFO is complete, each candidate shore route i gets a pShare share
// NODE_BROKER_PING_i -> NODE_BROKER_PING (re-requested every iteration, since pShare may start
// later and a MOOSDB keeps only the last request) and, from the next iteration on, a ping every
// 5 s. A NODE_BROKER_ACK from a shore with the same time warp (and keyword, if one is set)
// connects that shore: the node posts NODE_PSHARE_VARS and asks its pShare for every bridge to
// the shore's input routes, once. Afterwards it pings every 15 s, so a restarted shore finds
// it again, and posts NODE_PSHARE_VARS each iteration. All of this is what the original's logs
// show (m2_berta, m34_bo_alpha).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "BridgeSpec.h"
#include "HostRecord.h"
#include "Posting.h"

struct NodeBrokerConfig {
  std::vector<std::string> try_routes;  // pShare input routes of candidate shores
  std::vector<BridgeSpec> bridges;      // in the order they are requested
  std::string keyword;                  // "" = none
  double time_warp = 1;                 // this community's MOOSTimeWarp
};

class NodeBroker {
 public:
  static constexpr double kSearchPingInterval = 5;      // s, until a shore acknowledges
  static constexpr double kConnectedPingInterval = 15;  // s, afterwards

  struct TryHost {
    std::string route;
    unsigned pings_sent = 0;
    unsigned acks = 0;
    bool share_requested = false;
    double last_ping = -1;
    std::string shore_community;
    std::string shore_ip;
    std::string shore_warp;
  };
  struct Shore {
    HostRecord record;
    std::string route;  // where this node's bridges go
    bool bridged = false;
  };

  explicit NodeBroker(NodeBrokerConfig config);

  void handleHostInfo(const std::string& spec);
  // False (and counted as bad) if the ack is incomplete or its warp or key does not match.
  bool handleAck(const std::string& spec);
  // TRY_SHORE_HOST mail or a try_shore_host line: "pshare_route=ROUTE" (or just ROUTE).
  // False if it names no route or a route already tried.
  bool addTryHost(const std::string& spec);

  Postings iterate(double now);

  const NodeBrokerConfig& config() const { return config_; }
  const HostRecord& host() const { return host_; }
  bool hostValid() const { return host_valid_; }
  const std::vector<TryHost>& tryHosts() const { return try_hosts_; }
  const std::map<std::string, Shore>& shores() const { return shores_; }
  unsigned hostInfoOk() const { return host_ok_; }
  unsigned hostInfoBad() const { return host_bad_; }
  unsigned hostInfoChanges() const { return host_changes_; }
  unsigned pshareCmdsPosted() const { return pshare_cmds_; }
  unsigned badAcks() const { return bad_acks_; }
  bool anyPingSent() const;
  bool anyShoreBridged() const;
  // NODE_PSHARE_VARS: the aliases the shore will see, in request order.
  std::string pshareVars() const;

 private:
  NodeBrokerConfig config_;
  HostRecord host_;
  bool host_valid_ = false;
  std::vector<TryHost> try_hosts_;
  std::map<std::string, Shore> shores_;  // by shore community
  unsigned host_ok_ = 0;
  unsigned host_bad_ = 0;
  unsigned host_changes_ = 0;
  unsigned pshare_cmds_ = 0;
  unsigned bad_acks_ = 0;
};
