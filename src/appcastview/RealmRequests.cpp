#include "RealmRequests.h"

#include "MBUtils.h"

RealmRequests::RealmRequests(std::string client, std::string community)
    : client_(std::move(client)), community_(std::move(community)) {}

std::string RealmRequests::value(const RealmCastFormat& f, const std::string& proc,
                                 const std::vector<std::string>& vars) const {
  std::string v = "client=" + client_ + ",duration=" + doubleToStringX(kDuration, 1);
  for (auto [on, tag] :
       {std::pair{!f.show_source, "nosrc"}, std::pair{!f.show_community, "nocomm"},
        std::pair{!f.show_subscriptions, "nosub"}, std::pair{f.mask, "mask"},
        std::pair{f.wrap, "wrap"}, std::pair{f.trunc, "trunc"}, std::pair{f.utc, "utc"}})
    if (on) v += std::string(",") + tag;
  if (vars.empty()) return v + ",proc=" + proc;
  std::string list;
  for (const std::string& var : vars) list += (list.empty() ? "" : ":") + var;
  return v + ",vars=" + list;
}

std::vector<RequestPost> RealmRequests::due(const RealmCastFormat& format, const std::string& node,
                                            const std::string& proc,
                                            const std::vector<std::string>& vars, double now_real) {
  const bool watch = !vars.empty();
  if (!watch && (node.empty() || proc.empty())) return {};
  const std::string v = value(format, proc, vars);
  const std::string to = watch ? "all" : node;
  if (v == last_value_ && to == last_node_ && now_real - last_time_ < kPeriod) return {};
  last_value_ = v, last_node_ = to, last_time_ = now_real;
  if (watch) return {{"REALMCAST_REQ", v}, {"REALMCAST_REQ_ALL", v}};
  if (MOOSStrCmp(node, community_)) return {{"REALMCAST_REQ", v}};
  return {{"REALMCAST_REQ_" + toupper(node), v}};
}
