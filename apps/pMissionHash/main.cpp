// pMissionHash: the mission hash a headless mission has no pMarineViewer to make.
#include <iostream>

#include "PMissionHash.h"
#include "WebOption.h"

int main(int argc, char* argv[]) {
  if (answerWebOption(argc, argv, "pMissionHash", std::cout)) return 0;
  PMissionHash app;
  return app.Main(argc, argv, "pMissionHash");
}
