#include "MacViewPanes.h"

#include "DrawList.h"

namespace {

void counts(std::string& j, const std::string& name, unsigned ac, unsigned cw, unsigned rw) {
  j += "{\"name\":";
  appendJsonString(j, name);
  j += ",\"ac\":" + std::to_string(ac) + ",\"cw\":" + std::to_string(cw) +
       ",\"rw\":" + std::to_string(rw) + "}";
}

}  // namespace

bool MacViewPanes::add(const AppCast& cast) {
  const AppCastTree::Added a = tree_.add(cast);
  if (node_.empty()) node_ = cast.getNodeName();
  return a != AppCastTree::Added::Update || cast.getNodeName() == node_;
}

void MacViewPanes::select(const std::string& node, const std::string& app) {
  node_ = node;
  app_ = app;
}

std::string MacViewPanes::json() const {
  std::string j = "{\"t\":\"appcast\",\"nodes\":[";
  for (size_t i = 0; i < tree_.nodes().size(); ++i) {
    const AppCastTree::Node& n = tree_.nodes()[i];
    if (i) j += ",";
    counts(j, n.name, n.received(), n.configWarnings(), n.runWarnings());
  }
  j += "],\"apps\":[";
  std::string report;
  if (const AppCastTree::Node* n = tree_.node(node_)) {
    for (size_t i = 0; i < n->apps.size(); ++i) {
      const AppCastTree::App& a = n->apps[i];
      if (i) j += ",";
      counts(j, a.name, a.received, a.configWarnings(), a.runWarnings());
    }
    if (const AppCastTree::App* a = tree_.app(node_, app_)) report = a->latest.getFormattedString();
  }
  j += "],\"node\":";
  appendJsonString(j, node_);
  j += ",\"app\":";
  appendJsonString(j, app_);
  j += ",\"report\":";
  appendJsonString(j, report);
  return j + "}";
}
