// pXRelay: the guide's first example app (4.8), relaying a counter between two instances.
#include "PXRelay.h"

int main(int argc, char* argv[]) {
  PXRelay app;
  return app.Main(argc, argv, "pXRelay");
}
