// uFldMessageHandler: posts the contents of incoming node messages (users guide ch. 96).
#include "UFldMessageHandler.h"

int main(int argc, char* argv[]) {
  UFldMessageHandler app;
  return app.Main(argc, argv, "uFldMessageHandler");
}
