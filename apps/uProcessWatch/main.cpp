// uProcessWatch: reports which of the watched MOOS apps are missing from the MOOSDB.
#include "UProcessWatch.h"

int main(int argc, char* argv[]) {
  UProcessWatch app;
  return app.Main(argc, argv, "uProcessWatch");
}
