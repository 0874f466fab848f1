// pMissionEval: grades a headless mission and writes the result line.
#include <iostream>

#include "PMissionEval.h"
#include "WebOption.h"

int main(int argc, char* argv[]) {
  if (answerWebOption(argc, argv, "pMissionEval", std::cout)) return 0;
  PMissionEval app;
  return app.Main(argc, argv, "pMissionEval");
}
