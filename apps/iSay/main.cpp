// iSay: speaks SAY_MOOS requests through the system's speech program.
#include "ISay.h"

int main(int argc, char* argv[]) {
  ISay app;
  return app.Main(argc, argv, "iSay");
}
