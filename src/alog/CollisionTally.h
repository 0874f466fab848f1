// alogcd's logic: tally the ENCOUNTER, NEAR_MISS and COLLISION postings a collision
// detector (uFldCollisionDetect) made; each value is the closest point of approach in m.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>

struct AlogEntry;

class CollisionTally {
 public:
  // Counts the entry if it is one of the three; `event_line` gets "time,TYPE,cpa" for
  // near misses and collisions (the --tfile lines), else is cleared.
  void add(const AlogEntry& entry, std::string& event_line);
  void printReport(std::ostream& os, uint64_t total_lines) const;
  void printTerse(std::ostream& os) const;
  // 0: encounters and no collisions; 2: collisions; 3: neither collisions nor encounters.
  int exitCode() const;

 private:
  struct Kind {
    uint64_t count = 0;
    double sum = 0;
    double worst = 0;
    void add(double cpa);
    std::string average() const;
  };
  Kind encounters_, near_misses_, collisions_;
};
