// pMarinePIDV22 (also built as pMarinePID; the name selects the default ProcessConfig block).
#include "PMarinePID.h"

#ifndef PID_APP_NAME
#define PID_APP_NAME "pMarinePIDV22"
#endif

int main(int argc, char* argv[]) {
  PMarinePID app;
  return app.Main(argc, argv, PID_APP_NAME);
}
