// uFldNodeBroker: connects a vehicle community to a shoreside (users guide ch. 93).
#include "UFldNodeBroker.h"

int main(int argc, char* argv[]) {
  UFldNodeBroker app;
  return app.Main(argc, argv, "uFldNodeBroker");
}
