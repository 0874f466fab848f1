// pSearchGrid: a grid over the operation area counting where vehicles have been.
#include "PSearchGrid.h"

int main(int argc, char* argv[]) {
  PSearchGrid app;
  return app.Main(argc, argv, "pSearchGrid");
}
