// A REALMCAST_REQ (users guide 68.4.3, 68.5, 68.6):
//   client=pmv,duration=5,nosrc,nocomm,mask,wrap,proc=pHelmIvP
//   client=pmv,duration=5,vars=DEPLOY:RETURN:STATION_KEEP
// `proc` names a channel (a realmcast of that app's subscriptions and publications), `vars`
// a watch list (one WATCHCAST per variable). The bare tags switch the format; a tag that is
// absent is off, so each request sets the client's whole format. The guide spells two tags
// two ways, and both are taken: nocom/nocomm, nosub/nosubs.
#pragma once

#include <optional>
#include <string>
#include <vector>

struct RealmCastFormat {
  bool show_source = true;         // nosrc drops the Source column
  bool show_community = true;      // nocom drops the Comm column
  bool show_subscriptions = true;  // nosub drops the Subscriptions block
  bool mask = false;               // drops never-written variables
  bool wrap = false;               // long values over several lines (wrap_length)
  bool trunc = false;              // long values cut (trunc_length)
  bool utc = false;                // times since 1970 instead of since pRealm started
  bool operator==(const RealmCastFormat&) const = default;
};

struct RealmCastRequest {
  std::string client;
  double duration = 0;  // real seconds
  std::string proc;
  std::vector<std::string> vars;
  RealmCastFormat format;

  bool isWatch() const { return !vars.empty(); }
  // What the request asks for, as pRealm's appcast shows it: the channel, or "vars=A,B".
  std::string content() const;
  // Nothing without a client, a positive duration, and a proc or vars.
  static std::optional<RealmCastRequest> parse(const std::string& text);
};
