// Finds behavior libraries (libBHV_<Type>.so) in directories and registers their
// createBehavior() factories, with Boost.DLL.
#pragma once

#include <string>
#include <vector>

#include "BehaviorRegistry.h"

struct LibraryLoadReport {
  std::vector<std::string> lines;   // progress, in the helm's start-up wording
  std::vector<std::string> errors;  // each names the directory or file at fault
};

// Every library found is loaded, used or not, as the guide describes; the first directory
// providing a type wins. A library that fails to load or lacks the factory is an error
// naming the file, and the others still load.
void loadBehaviorDirectory(const std::string& dir, BehaviorRegistry& registry,
                           LibraryLoadReport& report);

// The directories to search, in order: IVP_BEHAVIOR_DIRS (colon-separated), then the
// helm's behavior_dir parameters, then this build tree's own behavior folder.
std::vector<std::string> behaviorSearchPath(const std::vector<std::string>& behavior_dirs);
