// uFldCollObDetect: vehicle / obstacle encounters, near misses and collisions.
#include "UFldCollObDetect.h"

int main(int argc, char* argv[]) {
  UFldCollObDetect app;
  return app.Main(argc, argv, "uFldCollObDetect");
}
