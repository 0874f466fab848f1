// uFldShoreBroker: connects vehicle communities to the shoreside (users guide ch. 94).
#include "UFldShoreBroker.h"

int main(int argc, char* argv[]) {
  UFldShoreBroker app;
  return app.Main(argc, argv, "uFldShoreBroker");
}
