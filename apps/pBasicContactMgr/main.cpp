// pBasicContactMgr: the older name of pContactMgrV20, which many of the original's missions
// still launch; the same manager and parameters (docs/pcontactmgrv20.md).
#include "PContactMgr.h"

int main(int argc, char* argv[]) {
  PContactMgr app("pBasicContactMgr");
  return app.Main(argc, argv, "pBasicContactMgr");
}
