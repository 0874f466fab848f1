// pShare: variables shared between MOOS communities over LCM (docs/pshare.md).
#include "PShare.h"

int main(int argc, char* argv[]) {
  PShare app;
  return app.Main(argc, argv, "pShare");
}
