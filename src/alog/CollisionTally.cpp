#include "CollisionTally.h"

#include <algorithm>
#include <ostream>

#include "AlogEntry.h"
#include "MBUtils.h"
#include "NumberFormat.h"
#include "TextPadding.h"

void CollisionTally::Kind::add(double cpa) {
  worst = count == 0 ? cpa : std::min(worst, cpa);
  ++count;
  sum += cpa;
}

std::string CollisionTally::Kind::average() const {
  return doubleToString(count ? sum / static_cast<double>(count) : 0.0, 2);
}

void CollisionTally::add(const AlogEntry& entry, std::string& event_line) {
  event_line.clear();
  Kind* kind = nullptr;
  if (entry.var == "ENCOUNTER") kind = &encounters_;
  if (entry.var == "NEAR_MISS") kind = &near_misses_;
  if (entry.var == "COLLISION") kind = &collisions_;
  if (!kind) return;
  double cpa = 0;
  // Values are a bare range or a "cpa=R,..." report; both are accepted.
  const std::string value(trimmedValue(entry));
  if (!setDoubleOnString(cpa, value) && !tokParse(value, "cpa", ',', '=', cpa)) return;
  kind->add(cpa);
  if (kind != &encounters_) {
    event_line = doubleToString(entry.timestamp, 3) + "," + std::string(entry.var) + "," +
                 doubleToString(cpa, 2);
  }
}

void CollisionTally::printReport(std::ostream& os, uint64_t total_lines) const {
  const std::string rule(41, '=');
  os << withCommas(total_lines) << " total alog file lines.\n\n";
  os << rule << "\n" << padRight("Collision Report:", rule.size()) << "\n" << rule << "\n";
  os << "Encounters:  " << encounters_.count << "  (avg " << encounters_.average() << " m)\n";
  os << "Near Misses: " << near_misses_.count << "  (avg " << near_misses_.average() << " m)\n";
  os << "Collisions:  " << collisions_.count << "  (avg " << collisions_.average() << " m)\n";
  if (collisions_.count) os << "Collision Worst: " << doubleToString(collisions_.worst, 2) << "\n";
}

void CollisionTally::printTerse(std::ostream& os) const {
  os << encounters_.count << "/" << near_misses_.count << "/" << collisions_.count << "\n";
}

int CollisionTally::exitCode() const {
  if (collisions_.count) return 2;
  return encounters_.count ? 0 : 3;
}
