// pNodeReporter: the node report of users guide ch. 52.
#include "PNodeReporter.h"

int main(int argc, char* argv[]) {
  PNodeReporter app;
  return app.Main(argc, argv, "pNodeReporter");
}
