// uFldObstacleSim's logic without MOOS (users guide ch. 61). The ground-truth obstacles of
// an obstacle file go out on KNOWN_OBSTACLE (for shoreside apps) and GIVEN_OBSTACLE (shared
// to the vehicles), drawn on VIEW_POLYGON with the region; or, in points mode, as simulated
// sensor returns on each vehicle's TRACKED_FEATURE_<VNAME> (and VIEW_POINT). Everything is
// posted at start, every refresh_interval, and whenever a new vehicle is heard from. With a
// reset interval (or UFOS_RESET) the field is regenerated once every vehicle is reset_range
// clear of the region.
#pragma once

#include <map>
#include <random>
#include <string>
#include <vector>

#include "ObstacleFile.h"
#include "PolygonView.h"
#include "Posting.h"

struct ObstacleSimSettings {
  std::string obstacle_file;
  PolygonStyle poly_style{"invisible", "gray50", "gray50", "white", 1, 1, 0.15};
  bool draw_region = true;
  std::string region_edge_color = "gray50";
  std::string region_vertex_color = "white";
  bool post_points = false;
  unsigned int rate_points = 5;  // per obstacle in range, per vehicle, per iteration
  double point_size = 2;
  double min_duration = -1;
  double max_duration = -1;
  double refresh_interval = -1;
  double reset_interval = -1;
  double reset_range = 10;
  bool reuse_ids = true;
  double sensor_range = 50;
  bool post_visuals = true;
  // Drifting (ours; the guide's obstacles may "drift", 58.3.2 and 61.5.1): every obstacle
  // moves at drift_speed m/s towards drift_heading, and is posted again once it has moved
  // drift_repost metres since its last post.
  double drift_heading = 0;
  double drift_speed = 0;
  double drift_repost = 0.5;
};

class ObstacleSimulator {
 public:
  ObstacleSimulator(ObstacleSimSettings settings, ObstacleField field, unsigned int seed);

  // PLOGGER_CMD (the logger keeps a copy of the obstacle file) and UFOS_MIN_RNG.
  Postings startupPostings() const;
  // False when the report cannot be read; a vehicle heard from the first time gets the
  // obstacles posted again.
  bool handleNodeReport(const std::string& report);
  // VEHICLE_CONNECT and OBM_CONNECT: post everything again.
  void requestRepost() { m_repost = true; }
  // UFOS_RESET: reset as soon as every vehicle is clear of the region.
  void requestReset() { m_reset_pending = true; }
  // UFOS_POINT_SIZE: bigger, smaller or a size; false otherwise.
  bool handlePointSize(const std::string& value);
  // UFOS_DRIFT: "heading,speed" (degrees, m/s); false otherwise.
  bool handleDrift(const std::string& value);

  Postings iterate(double now);

  struct Obstacle {
    ObstacleSpec spec;
    unsigned int points_posted = 0;
    unsigned int given_posted = 0;
  };
  struct Vehicle {
    double x = 0, y = 0;
    std::string color;
  };
  const ObstacleSimSettings& settings() const { return m_settings; }
  const ObstacleField& field() const { return m_field; }
  const std::vector<Obstacle>& obstacles() const { return m_obstacles; }
  const std::map<std::string, Vehicle>& vehicles() const { return m_vehicles; }
  unsigned int viewablesPosted() const { return m_viewables_posted; }
  unsigned int obstaclesPosted() const { return m_obstacles_posted; }
  bool resetPending() const { return m_reset_pending; }
  bool newlyExited() const { return m_newly_exited; }
  double resetTime() const { return m_reset_time; }
  unsigned int resetTotal() const { return m_reset_total; }
  // Least distance of any vehicle to the region (0 inside), -1 with no vehicle or region.
  double minRegionRange() const;

 private:
  void takeField(std::vector<ObstacleSpec> specs);
  void drift(double now);
  void postAll(Postings& out);
  void postPoints(Postings& out);
  bool resetNow(double now, Postings& out);

  ObstacleSimSettings m_settings;
  ObstacleField m_field;
  std::mt19937 m_rng;
  std::vector<Obstacle> m_obstacles;
  std::map<std::string, Vehicle> m_vehicles;
  bool m_started = false;
  bool m_repost = false;
  double m_last_post = 0;
  unsigned int m_viewables_posted = 0;
  unsigned int m_obstacles_posted = 0;
  bool m_reset_pending = false;
  bool m_newly_exited = false;
  bool m_was_clear = true;  // no vehicle is clear of the region
  double m_reset_time = -1;
  unsigned int m_reset_total = 0;
  unsigned int m_next_id = 0;
  unsigned long m_point_count = 0;
  double m_drift_time = -1;
  double m_drifted = 0;  // metres moved since the last post
};
