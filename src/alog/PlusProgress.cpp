#include "PlusProgress.h"

#include <ostream>

void PlusProgress::at(uint64_t line_number) {
  if (!on_) return;
  while (line_number >= (pluses_ + 1) * 10000) {
    os_ << '+';
    ++pluses_;
  }
}

void PlusProgress::finish() {
  if (on_) os_ << '\n';
}
