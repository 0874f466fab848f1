// uMayFinish: blocks a launch script until the mission says it is done, or runs too long.
#include <iostream>

#include "AppCommandLine.h"
#include "UMayFinish.h"
#include "WebOption.h"

int main(int argc, char* argv[]) {
  if (answerWebOption(argc, argv, "uMayFinish", std::cout)) return 0;
  UMayFinish app;
  const int rc = app.Main(argc, argv, "uMayFinish");
  const AppCommandLine cl = AppCommandLine::parse(argc, argv);
  if (cl.help || cl.example || cl.interface || cl.version) return rc;
  if (auto outcome = app.exitCode()) return *outcome;
  // The script must not mistake these for "finished" (0) or "timed out" (1).
  return rc != 0 ? UMayFinish::kCouldNotRun : UMayFinish::kInterrupted;
}
