// pRealm (users guide ch. 68): a shadow copy of its MOOSDB, built by subscribing to every
// variable the DB's DB_RWSUMMARY names, from which it answers REALMCAST_REQ with realmcasts
// (a channel's subscriptions and publications, REALMCAST) or watchcasts (one variable's
// latest post, WATCHCAST), and tells viewers it exists with REALMCAST_CHANNELS. Casts are
// paced in real time, whatever the time warp.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "AppCastingMOOSApp.h"
#include "ChannelSummary.h"
#include "CommunityShadow.h"
#include "RealmClients.h"

class PRealm : public AppCastingMOOSApp {
 public:
  PRealm();

  const CommunityShadow& Shadow() const { return *shadow_; }

 protected:
  bool OnStartUp() override;
  bool OnConnectToServer() override;
  bool OnNewMail(MOOSMSG_LIST& mail) override;
  bool Iterate() override;
  bool buildReport() override;

 private:
  void DeclareParams();
  void RegisterVariables();
  void OnRequest(const std::string& text);
  void PostChannels();
  void PostCasts();
  std::vector<std::string> Channels() const;

  // Parameters (68.2); out-of-range values are clipped, as the guide says.
  double relcast_interval_ = 0.8;  // [0.4, 15] real seconds between casts
  double summary_interval_ = 5;    // [1, 10] real seconds (the original's default)
  int wrap_length_ = 90;
  int trunc_length_ = 270;
  int msg_max_hist_ = 10;

  std::unique_ptr<CommunityShadow> shadow_;
  RealmClients clients_;
  ChannelSummaryTimer summary_timer_{summary_interval_};
  std::map<std::string, unsigned> cast_counts_;  // realmcasts per channel
};
