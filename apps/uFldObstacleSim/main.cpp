// uFldObstacleSim: ground-truth obstacles from a file, shared to the fleet as polygons or as
// simulated sensor points (users guide ch. 61).
#include "UFldObstacleSim.h"

int main(int argc, char* argv[]) {
  UFldObstacleSim app;
  return app.Main(argc, argv, "uFldObstacleSim");
}
