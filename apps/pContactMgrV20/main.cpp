// pContactMgrV20: managing platform contacts (users guide ch. 49).
#include "PContactMgr.h"

int main(int argc, char* argv[]) {
  PContactMgr app("pContactMgrV20");
  return app.Main(argc, argv, "pContactMgrV20");
}
