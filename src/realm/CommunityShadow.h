// pRealm's shadow copy of its MOOSDB (users guide 68.1): what each app subscribes to and
// publishes, from the DB's DB_RWSUMMARY, and the latest message of every variable heard.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "MOOSMsg.h"

class CommunityShadow {
 public:
  explicit CommunityShadow(std::string community);

  // What a DB_RWSUMMARY brought that was not known before.
  struct Change {
    std::vector<std::string> new_vars;  // to subscribe to
    std::vector<std::string> new_apps;
  };
  Change applyRWSummary(const std::string& summary);
  void onMail(const CMOOSMsg& msg);

  // "MOOSDB_<community>": the DB's own channel (its DB_* publications).
  std::string dbName() const { return "MOOSDB_" + community_; }
  const std::string& community() const { return community_; }
  // The DB and every app of the latest summary, sorted.
  std::vector<std::string> knownApps() const;
  std::set<std::string> subscriptions(const std::string& app) const;
  // For the DB's channel: the variables last written by the DB.
  std::set<std::string> publications(const std::string& app) const;
  // Variables some app subscribes to / publishes, and the union.
  size_t subscribedVarCount() const;
  size_t publishedVarCount() const;
  size_t uniqueVarCount() const;

  const CMOOSMsg* latest(const std::string& var) const;

 private:
  struct AppVars {
    std::set<std::string> subs, pubs;
  };
  std::string community_;
  std::map<std::string, AppVars> apps_;
  std::set<std::string> known_vars_;
  std::map<std::string, CMOOSMsg> latest_;
};
