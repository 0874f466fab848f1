// pAutoPoke: the DEPLOY a person would click, posted by itself in headless missions.
#include <iostream>

#include "PAutoPoke.h"
#include "WebOption.h"

int main(int argc, char* argv[]) {
  if (answerWebOption(argc, argv, "pAutoPoke", std::cout)) return 0;
  PAutoPoke app;
  return app.Main(argc, argv, "pAutoPoke");
}
