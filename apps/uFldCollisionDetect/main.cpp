// uFldCollisionDetect: detecting encounters, near misses and collisions (users guide ch. 97).
#include "UFldCollisionDetect.h"

int main(int argc, char* argv[]) {
  UFldCollisionDetect app;
  return app.Main(argc, argv, "uFldCollisionDetect");
}
