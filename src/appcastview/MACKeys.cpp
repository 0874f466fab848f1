#include "MACKeys.h"

#include "ViewerIds.h"

bool MACKeys::pickNode(char id) {
  const auto index = viewerIndex(id);
  if (!index || *index >= tree_.nodes().size()) return false;
  const std::string& name = tree_.nodes()[*index].name;
  if (name != view_.node) view_.app.clear();
  view_.node = name;
  view_.content = MACContent::Procs;
  return true;
}

bool MACKeys::pickApp(char id) {
  const AppCastTree::Node* node = tree_.node(view_.node);
  const auto index = viewerIndex(id);
  if (!node || !index || *index >= node->apps.size()) return false;
  view_.app = node->apps[*index].name;
  view_.content = MACContent::AppCast;
  return true;
}

bool MACKeys::onKey(char c) {
  switch (c) {
    case 'n':
      view_.content = MACContent::Nodes;
      return true;
    case 'p':
      view_.content = view_.node.empty() ? MACContent::Nodes : MACContent::Procs;
      return true;
    case 'h':
      if (view_.content == MACContent::Help) {
        view_.content = view_.before_help;
      } else {
        view_.before_help = view_.content;
        view_.content = MACContent::Help;
      }
      return true;
    case ' ':
    case 'u':
      view_.refresh = RefreshMode::Paused;
      return true;
    case 'e':
      view_.refresh = RefreshMode::Events;
      return true;
    case 'r':
      view_.refresh = RefreshMode::Streaming;
      return true;
    default:
      break;
  }
  switch (view_.content) {
    case MACContent::Nodes:
      return pickNode(c);
    case MACContent::Procs:
    case MACContent::AppCast:
      return pickApp(c);
    case MACContent::Help:
      break;
  }
  return false;
}
