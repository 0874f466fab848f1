// The progress the original's aloghelm, alogcd and alogpare print while they read: a '+'
// for every 10,000 lines, then a newline.
#pragma once

#include <cstdint>
#include <iosfwd>

class PlusProgress {
 public:
  // Prints nothing when `on` is false.
  PlusProgress(std::ostream& os, bool on) : os_(os), on_(on) {}
  // The reader has reached line `line_number`.
  void at(uint64_t line_number);
  void finish();

 private:
  std::ostream& os_;
  bool on_;
  uint64_t pluses_ = 0;
};
