// uFldCollObDetect's logic without MOOS (not in the guide; inferred from the Bo-Alpha
// mission's configuration and the original's log, see docs/ufldcollobdetect.md). Every
// vehicle heard on NODE_REPORT is watched against every ground-truth obstacle of
// KNOWN_OBSTACLE. A vehicle closer than encounter_dist to an obstacle is in an encounter
// with it; when it moves out again the encounter is rated by its least distance: a
// collision under collision_dist, a near miss under near_miss_dist, else a plain encounter.
// Flags go out with $DIST, $VNAME, $ID, $ENC_CNT, $MISS_CNT and $COLL_CNT expanded, and the
// least distance of any vehicle to any obstacle ever on OB_GLOBAL_MIN.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "MissionFlag.h"
#include "Posting.h"
#include "XYPolygon.h"

struct ObstacleEncounterSettings {
  double collision_dist = 1;
  double near_miss_dist = 3;
  double encounter_dist = 10;
  std::vector<MissionFlag> encounter_flags;
  std::vector<MissionFlag> near_miss_flags;
  std::vector<MissionFlag> collision_flags;
};

struct ObstacleEncounter {
  double time = 0;  // when the vehicle moved out of encounter range
  std::string vname, obstacle;
  double dist = 0;   // the least distance
  std::string rank;  // "encounter", "near_miss" or "collision"
};

class ObstacleEncounters {
 public:
  explicit ObstacleEncounters(ObstacleEncounterSettings settings);
  const ObstacleEncounterSettings& settings() const { return m_settings; }

  // False when unreadable (no label or not a convex polygon).
  bool handleKnownObstacle(const std::string& text, double now);
  // False when the report has no name or no X/Y.
  bool handleNodeReport(const std::string& report);
  Postings iterate(double now);

  unsigned int encounters() const { return m_enc; }
  unsigned int nearMisses() const { return m_miss; }
  unsigned int collisions() const { return m_coll; }
  double globalMin() const { return m_global_min; }  // -1 before any distance
  const std::vector<ObstacleEncounter>& history() const { return m_history; }
  size_t obstacleCount() const { return m_obstacles.size(); }
  // Distances now of the vehicle/obstacle pairs within encounter range.
  std::vector<std::pair<std::string, double>> currentEncounters() const;

 private:
  struct Known {
    XYPolygon poly;
    double expires = -1;
  };
  struct Track {
    bool in_encounter = false;
    double least = 0;
    double now = -1;
  };
  void rate(double now, const std::string& vname, const std::string& ob, double dist,
            Postings& out);
  void postFlags(const std::vector<MissionFlag>& flags, const ObstacleEncounter& e,
                 Postings& out) const;

  ObstacleEncounterSettings m_settings;
  std::map<std::string, Known> m_obstacles;
  std::map<std::string, std::pair<double, double>> m_vehicles;
  std::map<std::pair<std::string, std::string>, Track> m_tracks;  // (vname, obstacle)
  unsigned int m_enc = 0, m_miss = 0, m_coll = 0;
  double m_global_min = -1;
  std::vector<ObstacleEncounter> m_history;
};
