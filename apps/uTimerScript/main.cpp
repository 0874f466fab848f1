// uTimerScript: a script of timed posts to the MOOSDB (users guide ch. 48).
#include "UTimerScript.h"

int main(int argc, char* argv[]) {
  UTimerScript app;
  return app.Main(argc, argv, "uTimerScript");
}
