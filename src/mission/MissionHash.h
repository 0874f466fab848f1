// The mission hash (guide ch. 65, 52.8, 67.3.5): "mhash=250117-1614B-MEEK-EROS,utc=..."
// names one run of a mission, so logs of the shoreside and every vehicle can be matched.
// The hash is the local date and time (YYMMDD-HHMM), a random letter and two random words.
#pragma once

#include <random>
#include <string>

struct MissionHash {
  std::string hash;  // "250117-1614B-MEEK-EROS"
  std::string utc;   // "1737148477.26" (when it was made)

  // Makes a new hash for the given Unix time (date and time in the local time zone).
  static MissionHash generate(double unix_time, std::mt19937& rng);
  // Reads a MISSION_HASH posting. A value without an "mhash=" field is taken as the hash.
  static MissionHash fromPosting(const std::string& posting);

  std::string posting() const;    // "mhash=250117-1614B-MEEK-EROS,utc=1737148477.26"
  std::string shortForm() const;  // "MEEK-EROS": the two words
  std::string longShort() const;  // "B-MEEK-EROS": the letter and the two words
};
