// The realmcast requests a viewer posts (users guide 46.10.3, 68.4.3, 68.5, 68.6) for what
// its realmcast pane shows, and only while it shows it: one channel of one node
//   REALMCAST_REQ = client=pmv,duration=5,nosrc,nocomm,proc=pHelmIvP
// or a watch cluster, to every node
//   REALMCAST_REQ = client=pmv,duration=5,vars=DEPLOY:RETURN
// The tags carry the pane's format; an absent tag is off, so each request sets the whole
// format. A request lasts kDuration real seconds and is renewed every kPeriod, and at once
// when the content or the format changes.
//
// Where a request goes, as for appcast requests (ViewerRequests): to the viewer's own
// community as REALMCAST_REQ, to node N as REALMCAST_REQ_<N> (upper case), to every node as
// REALMCAST_REQ and REALMCAST_REQ_ALL: the names uFldShoreBroker's auto_bridge_realmcast
// bridges to the vehicles as REALMCAST_REQ.
#pragma once

#include <string>
#include <vector>

#include "RealmCastRequest.h"
#include "ViewerRequests.h"

class RealmRequests {
 public:
  static constexpr double kPeriod = 2.0;    // real seconds between renewals
  static constexpr double kDuration = 5.0;  // real seconds each request is honoured

  RealmRequests(std::string client, std::string community);

  // The request's value: the client, the duration, the format's tags, then proc= or vars=.
  std::string value(const RealmCastFormat& format, const std::string& proc,
                    const std::vector<std::string>& vars) const;
  // The posts due now for a channel of `node` (`vars` empty) or a watch cluster (`vars`,
  // to every node): none when nothing is asked for, or when the same was asked for less
  // than kPeriod ago.
  std::vector<RequestPost> due(const RealmCastFormat& format, const std::string& node,
                               const std::string& proc, const std::vector<std::string>& vars,
                               double now_real);
  // Forget the last request, so the next due() posts at once (the pane was hidden).
  void reset() { last_value_.clear(); }

 private:
  std::string client_;
  std::string community_;
  std::string last_value_, last_node_;
  double last_time_ = -1;
};
