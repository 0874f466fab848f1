// uFldCollisionDetect's logic without MOOS (users guide ch. 97): every pair of vehicles
// heard from on NODE_REPORT is watched; when their range stops closing and starts opening,
// the closest point of approach of that encounter is rated an encounter, a near miss or a
// collision, counted overall and per vehicle, and announced with the configured flags.
// An approach ends once the range has opened kHysteresis beyond its least value, and a new
// one begins once it has closed kHysteresis below its greatest value since.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "MissionFlag.h"
#include "MotionState.h"
#include "Posting.h"

class CMOOSGeodesy;

struct CollisionDetectorSettings {
  double encounter_range = 20;
  double near_miss_range = 6;
  double collision_range = 3;
  std::vector<MissionFlag> encounter_flags;
  std::vector<MissionFlag> near_miss_flags;
  std::vector<MissionFlag> collision_flags;
  std::vector<std::string> ignore_groups;  // a pair with both vehicles in these is skipped
  std::vector<std::string> reject_groups;  // reports of these vehicles are dropped
  bool pulse_render = true;
  double pulse_range = 20;
  double pulse_duration = 10;
  bool report_all_encounters = false;
  bool post_closest_range = false;
};

// Counts per vehicle, or for the whole field.
struct EncounterCounts {
  unsigned int encounters = 0;
  unsigned int near_misses = 0;
  unsigned int collisions = 0;
};

// One rated encounter.
struct Encounter {
  double time = 0;  // MOOS time the range began to open
  std::string v1, v2;
  double cpa = 0;
  std::string rank;  // "encounter", "near_miss" or "collision"
};

class CollisionDetector {
 public:
  // Ranges must move this far (m) for an approach to begin or end, so jitter between
  // uneven node reports does not count one pass twice.
  static constexpr double kHysteresis = 1.0;

  CollisionDetectorSettings& settings() { return m_settings; }
  const CollisionDetectorSettings& settings() const { return m_settings; }
  // Raises near_miss_range to collision_range and encounter_range to near_miss_range where
  // they are out of order (guide 97.2.1); one warning per change.
  std::vector<std::string> enforceRangeOrder();
  // COLLISION_DETECT_PARAMS and the zero totals, posted at start-up.
  Postings startupPostings() const;

  // Local coordinates for reports that carry only LAT/LON (a shoreside hears the vehicles'
  // reports as their pShare sends them: Berta's have no X/Y). May stay null.
  void setGeodesy(const CMOOSGeodesy* geodesy) { m_geodesy = geodesy; }
  // False when the report cannot be read; reports of reject groups are dropped (true).
  bool handleNodeReport(const std::string& report, double now);
  // One iteration; with `active` false (the conditions do not hold) ranges are followed
  // but nothing is rated or posted.
  Postings iterate(double now, bool active);

  const EncounterCounts& totals() const { return m_totals; }
  const std::map<std::string, EncounterCounts>& perVehicle() const { return m_per_vehicle; }
  const std::vector<Encounter>& encounters() const { return m_encounters; }
  double closestEver() const { return m_closest_ever; }

 private:
  struct Vehicle {
    MotionState state;
    std::string group;
    double time = 0;  // when the report was made (MOOS time)
  };
  struct PairTrack {
    bool have = false;
    double rx = 0, ry = 0;  // relative position (b - a) at the last iteration
    bool approaching = false;
    double closest = 0;   // least range of this approach, between iterations too
    double farthest = 0;  // greatest range since the last approach ended
  };
  bool ignored(const Vehicle& a, const Vehicle& b) const;
  void rate(double now, const std::string& a, const std::string& b, double cpa, Postings& out);
  void postFlags(const std::vector<MissionFlag>& flags, const Encounter& e, Postings& out) const;

  CollisionDetectorSettings m_settings;
  const CMOOSGeodesy* m_geodesy = nullptr;
  std::map<std::string, Vehicle> m_vehicles;
  std::map<std::pair<std::string, std::string>, PairTrack> m_pairs;
  EncounterCounts m_totals;
  std::map<std::string, EncounterCounts> m_per_vehicle;
  std::vector<Encounter> m_encounters;
  double m_closest_ever = -1;
  std::map<std::string, double> m_last_totals;
};
