// pLogger: the community's data logger (essentials.md §4, docs/plogger.md).
#include "PLogger.h"
#include "ShutdownSignals.h"

int main(int argc, char* argv[]) {
  PLogger app;
  // Before any thread starts, so that only the signal thread ever sees these signals.
  ShutdownSignals signals([&app](int) { app.RequestShutdown(); });
  return app.Main(argc, argv, "pLogger");
}
