// uTermCommand: poke the MOOSDB with pre-set values (users guide ch. 62).
#include "UTermCommand.h"

int main(int argc, char* argv[]) {
  UTermCommand app;
  return app.Main(argc, argv, "uTermCommand");
}
