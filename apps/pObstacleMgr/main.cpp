// pObstacleMgr: the vehicle's belief of its obstacles, and alerts to the helm (users
// guide ch. 58/70).
#include "ObstacleMgr.h"

int main(int argc, char* argv[]) {
  ObstacleMgr app;
  return app.Main(argc, argv, "pObstacleMgr");
}
