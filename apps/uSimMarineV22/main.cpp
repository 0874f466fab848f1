// uSimMarineV22 (also built as uSimMarine; the name selects the default ProcessConfig block).
#include <string>

#include "USimMarine.h"

#ifndef SIM_APP_NAME
#define SIM_APP_NAME "uSimMarineV22"
#endif

int main(int argc, char* argv[]) {
  // The deprecated uSimMarine turns as the guide's formula says; uSimMarineV22 also in
  // proportion to the speed (docs/vehicle-sim.md).
  USimMarine app(std::string(SIM_APP_NAME) == "uSimMarine" ? SimGeneration::Legacy
                                                           : SimGeneration::V22);
  return app.Main(argc, argv, SIM_APP_NAME);
}
