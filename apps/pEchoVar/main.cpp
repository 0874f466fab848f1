// pEchoVar: re-publishes variables under other names (echo) or re-mapped (flip).
#include "PEchoVar.h"

int main(int argc, char* argv[]) {
  PEchoVar app;
  return app.Main(argc, argv, "pEchoVar");
}
