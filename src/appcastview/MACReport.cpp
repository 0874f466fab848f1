#include "MACReport.h"

#include <sstream>

#include "TerminalColor.h"
#include "TextTable.h"
#include "ViewerIds.h"

namespace {

constexpr const char* kReverse = "\033[7m";

std::string titleLine(const AppCastTree& tree, const MACView& view, const MACTitle& t) {
  std::string left = t.viewer + ": ";
  if (view.content == MACContent::Procs)
    left += "Node: " + view.node;
  else if (view.content == MACContent::Help)
    left += "Help";
  else
    left += "Nodes (" + std::to_string(tree.nodes().size()) + ")";
  const std::string mode = refreshModeName(view.refresh);
  const std::string iteration = "(" + std::to_string(t.iteration) + ") ";
  const size_t used = left.size() + iteration.size() + mode.size();
  const size_t gap = used + 1 < AppCast::kBarWidth ? AppCast::kBarWidth - used : 1;
  const std::string shown = t.colors ? kReverse + mode + kColorReset : mode;
  return left + std::string(gap, ' ') + iteration + shown + "\n";
}

std::string idText(size_t index) {
  const auto id = viewerId(index);
  return id ? std::string(1, *id) : "-";
}

std::string warningColor(unsigned run_warnings, bool colors) {
  return colors && run_warnings > 0 ? *colorCode("red") : "";
}

std::string nodesTable(const AppCastTree& tree, bool colors) {
  TextTable table({"ID", "Node", "AC", "CW", "RW"});
  for (size_t i = 0; i < tree.nodes().size(); ++i) {
    const AppCastTree::Node& n = tree.nodes()[i];
    table.addRow({idText(i), n.name, std::to_string(n.received()),
                  std::to_string(n.configWarnings()), std::to_string(n.runWarnings())},
                 warningColor(n.runWarnings(), colors));
  }
  std::string out = table.render();
  if (tree.nodes().empty()) out += "(no appcasts received yet)\n";
  out += "\nHit a node ID to see its apps, h for help.\n";
  return out;
}

std::string procsTable(const AppCastTree& tree, const MACView& view, bool colors) {
  const AppCastTree::Node* node = tree.node(view.node);
  TextTable table({"ID", "App", "AC", "CW", "RW"});
  if (node)
    for (size_t i = 0; i < node->apps.size(); ++i) {
      const AppCastTree::App& a = node->apps[i];
      table.addRow({idText(i), a.name, std::to_string(a.received),
                    std::to_string(a.configWarnings()), std::to_string(a.runWarnings())},
                   warningColor(a.runWarnings(), colors));
    }
  return table.render() + "\nHit an app ID to see its appcast, n for the nodes, h for help.\n";
}

std::string appcastText(const AppCastTree& tree, const MACView& view, bool colors) {
  const AppCastTree::App* app = tree.app(view.node, view.app);
  if (!app) return "No app selected: n lists the nodes, p the apps of the selected node.\n";
  const std::string text = app->latest.getFormattedString();
  if (!colors || app->runWarnings() == 0) return text;
  // The header (bar, name line, bar) in red, as the viewers flag an app with run warnings.
  size_t end = text.find('\n');
  for (int line = 1; line < 3 && end != std::string::npos; ++line) end = text.find('\n', end + 1);
  if (end == std::string::npos) return text;
  return *colorCode("red") + text.substr(0, end) + kColorReset + text.substr(end);
}

const char* kHelp =
    "  n         The nodes (MOOS communities) heard from; hit an ID to pick one\n"
    "  p         The apps of the picked node; hit an ID to see its appcast\n"
    "  <ID>      Pick the node or app with that ID\n"
    "  h         This help; h again goes back\n"
    "  space, u  Paused refresh: ask for no appcasts\n"
    "  e         Events refresh: the picked app always, the others on a new run warning\n"
    "  r         Streaming refresh: every app, always (heavy traffic)\n"
    "  Ctrl-C    Quit\n";

}  // namespace

std::string macReport(const AppCastTree& tree, const MACView& view, const MACTitle& title) {
  std::ostringstream out;
  out << titleLine(tree, view, title);
  out << "Total AppCasts: " << tree.received() << "\n";
  if (view.content != MACContent::AppCast) out << std::string(AppCast::kBarWidth, '=') << "\n";
  switch (view.content) {
    case MACContent::Nodes:
      out << nodesTable(tree, title.colors);
      break;
    case MACContent::Procs:
      out << procsTable(tree, view, title.colors);
      break;
    case MACContent::AppCast:
      out << appcastText(tree, view, title.colors);
      break;
    case MACContent::Help:
      out << kHelp;
      break;
  }
  return out.str();
}
