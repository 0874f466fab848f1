#include "WatchClusterReport.h"

#include "MBUtils.h"
#include "TextTable.h"

std::vector<std::string> watchClusterLines(const RealmCastTree& tree, const WatchCluster& cluster,
                                           const std::string& var, const WatchReportOptions& o) {
  const bool one = !var.empty();
  std::vector<std::string> headers = {"Node"};
  if (one)
    headers.insert(headers.end(), {"Source", "Time", "Comm", var});
  else
    headers.insert(headers.end(), cluster.vars.begin(), cluster.vars.end());
  TextTable table(headers);
  for (const RealmCastTree::Node& n : tree.nodes()) {
    std::vector<std::string> row = {n.name};
    if (one) {
      auto it = n.watched.find(var);
      if (it == n.watched.end()) {
        row.insert(row.end(), {"-", "never", "-", "-"});
      } else {
        const WatchCast& w = it->second;
        row.insert(row.end(), {w.source, doubleToString(o.utc ? w.time : w.time - o.start_utc, 2),
                               w.community, w.value});
      }
    } else {
      for (const std::string& v : cluster.vars) {
        auto it = n.watched.find(v);
        row.push_back(it == n.watched.end() ? "-" : it->second.value);
      }
    }
    table.addRow(row);
  }
  const std::string title = one ? cluster.key + ": " + var : cluster.key;
  std::vector<std::string> lines = {title, std::string(title.size(), '='), ""};
  for (const std::string& l : parseString(table.render(), '\n')) lines.push_back(l);
  while (!lines.empty() && lines.back().empty()) lines.pop_back();
  return lines;
}
