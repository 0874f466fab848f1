// uSimMarineV22 (also built as uSimMarine; the name selects the default ProcessConfig block).
#include "USimMarine.h"

#ifndef SIM_APP_NAME
#define SIM_APP_NAME "uSimMarineV22"
#endif

int main(int argc, char* argv[]) {
  USimMarine app;
  return app.Main(argc, argv, SIM_APP_NAME);
}
