// uMAC's keys (users guide 90.3.1, Figure 244): 'n' the nodes, 'p' the apps of the selected
// node, 'h' help (again: back where it was); in the nodes mode an ID picks a node and shows
// its apps, in the apps mode (and while an appcast shows) an ID picks an app and shows its
// appcast. The refresh keys are uXMS's: space or 'u' paused, 'e' events, 'r' streaming.
#pragma once

#include "AppCastTree.h"
#include "MACView.h"

class MACKeys {
 public:
  MACKeys(MACView& view, const AppCastTree& tree) : view_(view), tree_(tree) {}

  // Applies one character. True if the screen should be drawn again now.
  bool onKey(char c);

 private:
  bool pickNode(char id);
  bool pickApp(char id);
  MACView& view_;
  const AppCastTree& tree_;
};
