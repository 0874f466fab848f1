// pDeadManPost: posts its deadflags when a heartbeat variable goes quiet.
#include "PDeadManPost.h"

int main(int argc, char* argv[]) {
  PDeadManPost app;
  return app.Main(argc, argv, "pDeadManPost");
}
