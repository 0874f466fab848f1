#include "ViewerRequests.h"

#include "MBUtils.h"

ViewerRequests::ViewerRequests(std::string viewer, std::string community)
    : viewer_(std::move(viewer)), community_(std::move(community)) {}

std::vector<RequestPost> ViewerRequests::to(const std::string& node, const std::string& app,
                                            const std::string& purpose, bool any) const {
  const std::string value = "node=" + node + ",app=" + app +
                            ",duration=" + doubleToString(kDuration, 1) + ",key=" + viewer_ + ":" +
                            purpose + ",thresh=" + (any ? "any" : "run_warning");
  if (node == "all") return {{"APPCAST_REQ", value}, {"APPCAST_REQ_ALL", value}};
  if (MOOSStrCmp(node, community_)) return {{"APPCAST_REQ", value}};
  return {{"APPCAST_REQ_" + toupper(node), value}};
}

std::vector<RequestPost> ViewerRequests::startUp() const { return to("all", "all", "all", true); }

std::vector<RequestPost> ViewerRequests::newNode(const std::string& node) const {
  return to(node, "all", "all", true);
}

std::vector<RequestPost> ViewerRequests::periodic(RefreshMode mode, const std::string& node,
                                                  const std::string& app, double now_real) {
  if (last_periodic_ >= 0 && now_real - last_periodic_ < kPeriod) return {};
  last_periodic_ = now_real;
  switch (mode) {
    case RefreshMode::Paused:
      return {};
    case RefreshMode::Streaming:
      return to("all", "all", "app", true);
    case RefreshMode::Events:
      break;
  }
  std::vector<RequestPost> out = to("all", "all", "app", false);
  if (!node.empty() && !app.empty())
    for (RequestPost& p : to(node, app, "sel", true)) out.push_back(std::move(p));
  return out;
}
