// alogmhash's logic: which MISSION_HASH a log belongs to. A vehicle's log may see the
// shoreside restart and post a new hash, so the odometry (from NAV_X/NAV_Y, while NAV_SPEED
// is above 0) accrued under each hash is tallied and the hash with the most wins.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

struct AlogEntry;

struct MissionHashSummary {
  std::string mhash;
  std::string utc;      // the utc field of the chosen hash's posting
  double odometry = 0;  // metres over the whole log
  double duration = 0;  // seconds, the time of the last NAV_X/NAV_Y position
  std::string name;     // node name from the MOOSDB's source "MOOSDB_<node>"
};

class MissionHashReport {
 public:
  void add(const AlogEntry& entry);
  MissionHashSummary summary() const;
  // The verbose report.
  void print(std::ostream& os, const std::string& file, uint64_t lines) const;

  // "ABE-073S-000M": name, duration in seconds and odometry in metres, three digits each.
  static std::string xhash(const MissionHashSummary& s);

 private:
  struct Hash {
    std::string mhash, utc;
    double odometry = 0;
  };
  std::vector<Hash> hashes_;  // in first-seen order
  size_t current_ = 0;        // index into hashes_, valid when non-empty
  double odometry_ = 0;
  double speed_ = 0;  // the latest NAV_SPEED
  double nav_duration_ = 0;
  bool have_x_ = false, have_point_ = false;
  double x_ = 0, last_x_ = 0, last_y_ = 0;
  std::string name_;
};
