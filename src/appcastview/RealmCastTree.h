// What a realmcast viewer knows (users guide 46.10.5-46.10.7, 68.4-68.6): the nodes heard
// from (a REALMCAST_CHANNELS, a realmcast or a watchcast), each node's channels and the
// latest realmcast of each, the watch clusters of the configuration and the latest watchcast
// of each variable on each node. Free of MOOS connections: the viewer feeds it mail.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "RealmCast.h"
#include "WatchCast.h"

// `watch_cluster = key=mission_top, vars=DEPLOY:RETURN` (46.10.7); lines with one key add
// their variables to the cluster (the Berta mission splits one over two lines).
struct WatchCluster {
  std::string key;
  std::vector<std::string> vars;
};

class RealmCastTree {
 public:
  struct Channel {
    std::string name;
    unsigned received = 0;
    std::optional<RealmCast> latest;
  };
  struct Node {
    std::string name;
    std::vector<Channel> channels;             // as the node's REALMCAST_CHANNELS lists them
    std::map<std::string, WatchCast> watched;  // by variable
  };

  bool addCluster(const std::string& spec, std::string& why);
  // Each returns the node the mail was about ("" when it could not be read).
  std::string addChannels(const std::string& text);  // node=<n>#channels=a,b,...,
  std::string add(const RealmCast& cast);
  std::string add(const WatchCast& cast);

  const std::vector<Node>& nodes() const { return nodes_; }
  const Node* node(const std::string& name) const;
  const Channel* channel(const std::string& node, const std::string& name) const;
  const std::vector<WatchCluster>& clusters() const { return clusters_; }
  const WatchCluster* cluster(const std::string& key) const;

 private:
  Node& nodeFor(const std::string& name);
  Channel& channelFor(Node& n, const std::string& name);
  std::vector<Node> nodes_;  // in the order first heard
  std::vector<WatchCluster> clusters_;
};
