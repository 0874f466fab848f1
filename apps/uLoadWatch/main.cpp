// uLoadWatch: warns when apps fall behind their AppTick (their *_ITER_GAP reports).
#include "ULoadWatch.h"

int main(int argc, char* argv[]) {
  ULoadWatch app;
  return app.Main(argc, argv, "uLoadWatch");
}
