// uMAC's screen (users guide 90.3.1, Figures 243 and 245). Every screen starts with a title
// line: on the left the viewer's MOOS name and "Nodes (N)" (the selected node's name in the
// apps mode), on the right the viewer's iteration in parentheses and the refresh mode (in
// reverse video on a terminal). Below it the count of appcasts received over all nodes,
// then:
//   nodes mode: "ID Node AC CW RW" per node (appcasts received, configuration and run
//               warnings summed over its apps' latest appcasts), in the order first heard;
//   apps mode:  "ID App AC CW RW" per app of the selected node;
//   appcast:    the selected app's latest appcast, as the app itself prints it;
//   help:       the keys.
// With colors, rows with run warnings are red (the guide's alert for an unseen warning).
#pragma once

#include <string>

#include "AppCastTree.h"
#include "MACView.h"

struct MACTitle {
  std::string viewer;  // the MOOS name, e.g. uMAC_4430
  unsigned iteration = 0;
  bool colors = false;  // terminal escapes (reverse-video mode, red rows)
};

std::string macReport(const AppCastTree& tree, const MACView& view, const MACTitle& title);
