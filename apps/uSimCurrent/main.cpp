// uSimCurrent: the water current at the vehicle's position, as drift for uSimMarineV22.
#include "USimCurrent.h"

int main(int argc, char* argv[]) {
  USimCurrent app;
  return app.Main(argc, argv, "uSimCurrent");
}
