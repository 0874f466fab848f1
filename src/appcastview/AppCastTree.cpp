#include "AppCastTree.h"

unsigned AppCastTree::Node::received() const {
  unsigned n = 0;
  for (const App& a : apps) n += a.received;
  return n;
}

unsigned AppCastTree::Node::configWarnings() const {
  unsigned n = 0;
  for (const App& a : apps) n += a.configWarnings();
  return n;
}

unsigned AppCastTree::Node::runWarnings() const {
  unsigned n = 0;
  for (const App& a : apps) n += a.runWarnings();
  return n;
}

AppCastTree::Added AppCastTree::add(const AppCast& cast) {
  const std::string& node_name = cast.getNodeName();
  const std::string& app_name = cast.getProcName();
  if (node_name.empty() || app_name.empty()) return Added::Update;
  ++received_;
  Added added = Added::Update;
  Node* node = nullptr;
  for (Node& n : nodes_)
    if (n.name == node_name) node = &n;
  if (!node) {
    nodes_.push_back({node_name, {}});
    node = &nodes_.back();
    added = Added::NewNode;
  }
  App* app = nullptr;
  for (App& a : node->apps)
    if (a.name == app_name) app = &a;
  if (!app) {
    node->apps.push_back({app_name, cast, 0});
    app = &node->apps.back();
    if (added == Added::Update) added = Added::NewApp;
  }
  app->latest = cast;
  ++app->received;
  return added;
}

const AppCastTree::Node* AppCastTree::node(const std::string& name) const {
  for (const Node& n : nodes_)
    if (n.name == name) return &n;
  return nullptr;
}

const AppCastTree::App* AppCastTree::app(const std::string& node_name,
                                         const std::string& app_name) const {
  const Node* n = node(node_name);
  if (!n) return nullptr;
  for (const App& a : n->apps)
    if (a.name == app_name) return &a;
  return nullptr;
}
