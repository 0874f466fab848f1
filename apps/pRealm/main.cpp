// pRealm: integrated scoping of the MOOSDB (users guide ch. 68).
#include "PRealm.h"

int main(int argc, char* argv[]) {
  PRealm app;
  return app.Main(argc, argv, "pRealm");
}
