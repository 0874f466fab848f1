// Appcasts as the apps of two nodes would post them, for the viewer tests.
#pragma once

#include <string>

#include "AppCast.h"

inline AppCast makeCast(const std::string& node, const std::string& app, unsigned iteration,
                        unsigned config_warnings = 0, unsigned run_warnings = 0,
                        const std::string& messages = "") {
  AppCast c;
  c.setNodeName(node);
  c.setProcName(app);
  c.setIteration(iteration);
  for (unsigned i = 0; i < config_warnings; ++i)
    c.addConfigWarning("bad line " + std::to_string(i));
  for (unsigned i = 0; i < run_warnings; ++i) c.addRunWarning("trouble " + std::to_string(i));
  c.setMessages(messages);
  return c;
}
