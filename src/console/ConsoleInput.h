// The keyboard of the terminal viewers (uXMS, uMAC, uHelmScope, uTermCommand): on a terminal,
// keys are read one at a time without Return and without echo (Ctrl-C still interrupts, and
// the terminal is restored however the program ends); from a pipe, the characters are read as
// they come, so scripts and tests can type commands too. Reads never block. A viewer running
// in the background of a terminal reads no keys.
#pragma once

#include <string>

class ConsoleInput {
 public:
  ConsoleInput();  // switches a terminal on stdin to key-at-a-time mode
  ~ConsoleInput();
  ConsoleInput(const ConsoleInput&) = delete;
  ConsoleInput& operator=(const ConsoleInput&) = delete;

  // Every character typed since the last call ("" if none, or once input has ended).
  std::string readAvailable();

 private:
  bool open_ = true;
};
