// pMarineViewer: watch and command a mission from a browser (docs/pmarineviewer.md).
#include "MarineViewer.h"

int main(int argc, char* argv[]) {
  MarineViewer app;
  return app.Main(argc, argv, "pMarineViewer");
}
