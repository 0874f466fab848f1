// pHostInfo: detects and posts this host's IP address and ports (users guide ch. 55).
#include "PHostInfo.h"

int main(int argc, char* argv[]) {
  PHostInfo app;
  return app.Main(argc, argv, "pHostInfo");
}
