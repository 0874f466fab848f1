#include "RealmCastTree.h"

#include <algorithm>

#include "MBUtils.h"

bool RealmCastTree::addCluster(const std::string& spec, std::string& why) {
  const std::string key = stripBlankEnds(tokStringParse(spec, "key", ',', '='));
  const std::string vars = stripBlankEnds(tokStringParse(spec, "vars", ',', '='));
  if (key.empty() || vars.empty()) {
    why = "a watch cluster needs key=<key> and vars=A:B:...";
    return false;
  }
  auto it = std::find_if(clusters_.begin(), clusters_.end(),
                         [&](const WatchCluster& c) { return c.key == key; });
  if (it == clusters_.end()) it = clusters_.insert(clusters_.end(), WatchCluster{key, {}});
  for (const std::string& v : parseString(vars, ':')) {
    const std::string var = stripBlankEnds(v);
    if (!var.empty() && std::find(it->vars.begin(), it->vars.end(), var) == it->vars.end())
      it->vars.push_back(var);
  }
  return true;
}

std::string RealmCastTree::addChannels(const std::string& text) {
  // Split at "#channels=" rather than at each '#': a community may hold one (a test DB's "#1").
  const size_t at = text.rfind("#channels=");
  if (!strBegins(text, "node=") || at == std::string::npos) return "";
  const std::string name = stripBlankEnds(text.substr(5, at - 5));
  if (name.empty()) return "";
  Node& n = nodeFor(name);
  for (const std::string& c : parseString(text.substr(at + 10), ','))
    if (!stripBlankEnds(c).empty()) channelFor(n, stripBlankEnds(c));
  return name;
}

std::string RealmCastTree::add(const RealmCast& cast) {
  if (cast.node.empty() || cast.proc.empty()) return "";
  Channel& c = channelFor(nodeFor(cast.node), cast.proc);
  ++c.received;
  c.latest = cast;
  return cast.node;
}

std::string RealmCastTree::add(const WatchCast& cast) {
  if (cast.node.empty() || cast.var.empty()) return "";
  nodeFor(cast.node).watched[cast.var] = cast;
  return cast.node;
}

const RealmCastTree::Node* RealmCastTree::node(const std::string& name) const {
  for (const Node& n : nodes_)
    if (n.name == name) return &n;
  return nullptr;
}

const RealmCastTree::Channel* RealmCastTree::channel(const std::string& node,
                                                     const std::string& name) const {
  if (const Node* n = this->node(node))
    for (const Channel& c : n->channels)
      if (c.name == name) return &c;
  return nullptr;
}

const WatchCluster* RealmCastTree::cluster(const std::string& key) const {
  for (const WatchCluster& c : clusters_)
    if (c.key == key) return &c;
  return nullptr;
}

RealmCastTree::Node& RealmCastTree::nodeFor(const std::string& name) {
  for (Node& n : nodes_)
    if (n.name == name) return n;
  nodes_.push_back(Node{name, {}, {}});
  return nodes_.back();
}

RealmCastTree::Channel& RealmCastTree::channelFor(Node& n, const std::string& name) {
  for (Channel& c : n.channels)
    if (c.name == name) return c;
  n.channels.push_back(Channel{name, 0, std::nullopt});
  return n.channels.back();
}
