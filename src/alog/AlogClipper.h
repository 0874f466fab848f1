// alogclip's logic: copy the header and the entries inside a time window, counting what
// was cut from the front and the back.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>

#include "TimeWindow.h"

class AlogReader;
class OutputBuffer;

struct ClipTally {
  uint64_t lines = 0;  // all entry lines seen
  uint64_t chars = 0;
  uint64_t front_lines = 0;
  uint64_t front_chars = 0;
  uint64_t back_lines = 0;
  uint64_t back_chars = 0;
};

class AlogClipper {
 public:
  explicit AlogClipper(TimeWindow window) : window_(window) {}
  void run(AlogReader& reader, OutputBuffer& out);
  const ClipTally& tally() const { return tally_; }

 private:
  TimeWindow window_;
  ClipTally tally_;
};

// The closing report ("Total lines clipped: ...").
void printClipReport(std::ostream& os, const std::string& in_file, const ClipTally& tally);
