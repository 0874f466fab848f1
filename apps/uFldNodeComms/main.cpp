// uFldNodeComms: simulated inter-vehicle communications (users guide ch. 95).
#include "UFldNodeComms.h"

int main(int argc, char* argv[]) {
  UFldNodeComms app;
  return app.Main(argc, argv, "uFldNodeComms");
}
