// uMACView's model (users guide 90.2) for its page: the appcasts received (AppCastTree, as
// uMAC files them), the node and app the user picked, and the panes as the viewer page's
// script (src/web/assets/viewer.js) draws them: nodes with their AC/CW/RW counts, the
// picked node's apps, the picked app's report. The first node heard is picked until the
// user picks another; an app is picked only by the user.
#pragma once

#include <string>

#include "AppCast.h"
#include "AppCastTree.h"

class MacViewPanes {
 public:
  // Files one appcast; true when the panes change (a new node or app, or the shown report).
  bool add(const AppCast& cast);
  void select(const std::string& node, const std::string& app);
  const std::string& node() const { return node_; }
  const std::string& app() const { return app_; }
  const AppCastTree& tree() const { return tree_; }

  // {"t":"appcast","nodes":[{"name":..,"ac":..,"cw":..,"rw":..}],"apps":[...],
  //  "node":..,"app":..,"report":..}
  std::string json() const;

 private:
  AppCastTree tree_;
  std::string node_, app_;
};
