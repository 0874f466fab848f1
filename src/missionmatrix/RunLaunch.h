// How one matrix run is started (docs/pmissionmatrix.md): the folder it runs in, the command,
// and its environment. Ours: <mission>/launch.sh ARGS --nogui --dir=<run folder> runs to its
// grade on free ports. The original's style: a copy of the mission folder, launch.sh
// --xlaunched --nogui ARGS (which returns once launched), uQueryDB waiting for the finish
// condition, then ktm; inside a network namespace of the run's own, so that missions on
// fixed ports run side by side.
#pragma once

#include <string>
#include <vector>

#include "MatrixPlan.h"

struct RunLaunch {
  std::vector<std::string> argv;
  std::vector<std::pair<std::string, std::string>> env;  // set in the child
  std::string cwd;
};

// Makes the run's folder (and, original style, its copy of the mission); false with `error`.
bool prepareRunFolder(const MatrixMission& mission, const MatrixRun& run, std::string& error);

// `bin`: the folder of our programs (uQueryDB, ktm, the apps a launch.sh calls by name).
RunLaunch runLaunch(const MatrixMission& mission, const MatrixRun& run,
                    const MatrixOptions& options, const std::string& bin, bool isolate);

// The folder a run's processes work in (for ktm when it has to be stopped).
std::string runWorkFolder(const MatrixMission& mission, const MatrixRun& run);

// Why a network namespace cannot be made here ("" when it can).
std::string isolationUnavailable();
