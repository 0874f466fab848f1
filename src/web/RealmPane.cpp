#include "RealmPane.h"

#include "DrawList.h"
#include "MBUtils.h"
#include "WatchClusterReport.h"

RealmPane::RealmPane(std::string client) : client_(client), requests_(std::move(client), "") {
  // 46.16.4: realmcast_show_masked defaults to true, "certain variables are excluded".
  format_.mask = true;
}

namespace {

// Each switch (46.10.6) by its parameter name, and the request format flag it sets.
struct Option {
  const char* name;
  bool RealmCastFormat::*flag;
};
constexpr Option kOptions[] = {
    {"realmcast_show_source", &RealmCastFormat::show_source},
    {"realmcast_show_community", &RealmCastFormat::show_community},
    {"realmcast_show_subscriptions", &RealmCastFormat::show_subscriptions},
    {"realmcast_show_masked", &RealmCastFormat::mask},
    {"realmcast_wrap_content", &RealmCastFormat::wrap},
    {"realmcast_trunc_content", &RealmCastFormat::trunc},
    {"realmcast_time_format_utc", &RealmCastFormat::utc}};

}  // namespace

const std::vector<std::string>& RealmPane::optionNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const Option& o : kOptions) v.push_back(o.name);
    return v;
  }();
  return names;
}

bool RealmPane::setOption(const std::string& name, const std::string& value) {
  for (const Option& o : kOptions) {
    if (!MOOSStrCmp(name, o.name)) continue;
    bool& f = format_.*o.flag;
    bool b = false;
    if (MOOSStrCmp(stripBlankEnds(value), "toggle"))
      b = !f;
    else if (!setBooleanOnString(b, stripBlankEnds(value)))
      return false;
    f = b;
    changed = true;
    return true;
  }
  return false;
}

void RealmPane::setHome(const std::string& community, double start_utc) {
  requests_ = RealmRequests(client_, community);
  start_utc_ = start_utc;
}

bool RealmPane::addCluster(const std::string& spec, std::string& why) {
  if (!tree_.addCluster(spec, why)) return false;
  autoSelect();
  return true;
}

void RealmPane::setFirstChannel(const std::string& channel) {
  first_channel_ = stripBlankEnds(channel);
  autoSelect();
}

bool RealmPane::mail(const std::string& var, const std::string& value) {
  std::string node;
  if (var == "REALMCAST_CHANNELS") {
    node = tree_.addChannels(value);
  } else if (var == "REALMCAST") {
    if (auto cast = RealmCast::parse(value)) node = tree_.add(*cast);
  } else if (var == "WATCHCAST") {
    if (auto cast = WatchCast::parse(value)) node = tree_.add(*cast);
  } else {
    return false;
  }
  if (node.empty()) return true;
  autoSelect();
  changed = true;
  return true;
}

void RealmPane::select(const std::string& node, const std::string& channel) {
  // A cluster key chosen in the nodes pane shows the whole cluster: no variable yet.
  node_ = node;
  channel_ = channel;
  autoSelect();
  changed = true;
}

// Nothing chosen yet: realmcast_channel's cluster, or else the first node heard from and
// its realmcast_channel, or else its first channel.
void RealmPane::autoSelect() {
  if (node_.empty() && tree_.cluster(first_channel_)) node_ = first_channel_;
  if (tree_.cluster(node_)) return;
  if (node_.empty() && !tree_.nodes().empty()) node_ = tree_.nodes().front().name;
  const RealmCastTree::Node* n = tree_.node(node_);
  if (!n || !channel_.empty() || n->channels.empty()) return;
  channel_ = tree_.channel(node_, first_channel_) ? first_channel_ : n->channels.front().name;
}

std::vector<RequestPost> RealmPane::requests(bool shown, double now_real) {
  if (!shown) {
    requests_.reset();
    return {};
  }
  if (const WatchCluster* c = tree_.cluster(node_))
    return requests_.due(format_, "", "", c->vars, now_real);
  return requests_.due(format_, node_, channel_, {}, now_real);
}

std::vector<std::string> RealmPane::lines() const {
  if (const WatchCluster* c = tree_.cluster(node_))
    return watchClusterLines(tree_, *c, channel_, {format_.utc, start_utc_});
  if (const RealmCastTree::Channel* c = tree_.channel(node_, channel_))
    if (c->latest) return c->latest->lines;
  return {};
}

std::string RealmPane::json() const {
  std::string j = "{\"t\":\"realmcast\",\"nodes\":[";
  bool first = true;
  auto item = [&](const std::string& name, const std::string& extra) {
    j += std::string(first ? "" : ",") + "{\"name\":" + jsonString(name) + extra + "}";
    first = false;
  };
  for (const RealmCastTree::Node& n : tree_.nodes()) item(n.name, ",\"cluster\":false");
  for (const WatchCluster& c : tree_.clusters()) item(c.key, ",\"cluster\":true");
  j += "],\"channels\":[";
  first = true;
  if (const WatchCluster* cluster = tree_.cluster(node_)) {
    for (const std::string& v : cluster->vars) item(v, "");
  } else if (const RealmCastTree::Node* node = tree_.node(node_)) {
    for (const RealmCastTree::Channel& c : node->channels)
      item(c.name, ",\"count\":" + std::to_string(c.received));
  }
  j += "],\"node\":" + jsonString(node_) + ",\"channel\":" + jsonString(channel_) + ",\"lines\":[";
  first = true;
  for (const std::string& l : lines()) {
    j += std::string(first ? "" : ",") + jsonString(l);
    first = false;
  }
  j += "],\"format\":{";
  first = true;
  for (const Option& o : kOptions) {
    j += std::string(first ? "" : ",") + jsonString(o.name) + ":" +
         (format_.*o.flag ? "true" : "false");
    first = false;
  }
  return j + "}}";
}
