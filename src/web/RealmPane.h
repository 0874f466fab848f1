// The viewer's realmcast pane (users guide 46.10.5-46.10.7) apart from MOOS and sockets:
// the mail pRealm sends (REALMCAST_CHANNELS, REALMCAST, WATCHCAST) in, the page's message
// out. The nodes pane lists the nodes heard from and then the watch cluster keys; the
// channels pane the chosen node's channels, or the chosen cluster's variables; the report
// pane the chosen channel's latest realmcast, or the cluster's table. The seven format
// switches (46.10.6) go into the requests, which the pane renews while it is shown.
#pragma once

#include <string>
#include <vector>

#include "RealmCastRequest.h"
#include "RealmCastTree.h"
#include "RealmRequests.h"

class RealmPane {
 public:
  // `client` names the viewer in its requests.
  explicit RealmPane(std::string client);
  // The viewer's own community (requests to it go unsuffixed) and its start (UTC), once
  // connected.
  void setHome(const std::string& community, double start_utc);

  // The configuration: a switch by its parameter name (realmcast_show_source...; "toggle"
  // flips it), a watch_cluster line, the realmcast_channel shown first.
  static const std::vector<std::string>& optionNames();
  bool setOption(const std::string& name, const std::string& value);
  bool addCluster(const std::string& spec, std::string& why);
  void setFirstChannel(const std::string& channel);

  // True when the mail was for the pane (it may have changed what the page shows).
  bool mail(const std::string& var, const std::string& value);
  // The page chose a node (or a cluster key) and a channel (or a cluster variable, or "").
  void select(const std::string& node, const std::string& channel);
  // The requests due now while the pane is shown; none while it is not.
  std::vector<RequestPost> requests(bool shown, double now_real);

  // {"t":"realmcast","nodes":[{"name":..,"cluster":..}],"channels":[{"name":..,"count":..}],
  //  "node":..,"channel":..,"lines":[..],"format":{<option>:bool,...}}
  std::string json() const;
  // Set by mail, selections and switches; the viewer clears it when it has sent json().
  bool changed = true;

  const RealmCastTree& tree() const { return tree_; }
  const RealmCastFormat& format() const { return format_; }

 private:
  void autoSelect();
  std::vector<std::string> lines() const;
  RealmCastTree tree_;
  std::string client_;
  RealmRequests requests_;
  RealmCastFormat format_;
  double start_utc_ = 0;
  std::string first_channel_;
  std::string node_, channel_;
};
