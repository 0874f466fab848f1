// pObstacleMgr's logic without MOOS (users guide ch. 58/70). Obstacles come from three
// sources: sensed points (TRACKED_FEATURE, clustered by label into a hull or a lasso),
// GIVEN_OBSTACLE mail (with a duration, forgotten without a refresh) and given_obstacle
// lines (held forever). Within an alert's range each obstacle is announced to its update
// variable, again on each change and again each time ownship comes back within range;
// removed obstacles are announced on OBM_RESOLVED. The distances to ownship go out on
// OBM_DIST_TO_OBJ and the least ever on OBM_MIN_DIST_EVER.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ObstacleAlert.h"
#include "ObstacleSpec.h"
#include "PointCluster.h"
#include "Posting.h"
#include "XYPolygon.h"

enum class DistPosting { Off, Close, All };

struct ObstacleManagerSettings {
  std::string point_var = "TRACKED_FEATURE";
  unsigned int max_pts_per_cluster = 20;
  double max_age_per_point = 20;  // seconds
  double alert_range = 20;        // until an alert request says otherwise
  double ignore_range = -1;       // points farther from ownship are ignored (-1: none are)
  ClusterShape shape;
  double given_max_duration = 60;  // -1 (off): GIVEN_OBSTACLE needs no duration
  DistPosting post_dist_to_polys = DistPosting::Close;
  bool post_view_polys = false;
  std::string obstacles_color = "blue";
  unsigned int poly_label_thresh = 25;
  unsigned int poly_shade_thresh = 100;
  unsigned int poly_vertex_thresh = 150;
  std::vector<ObstacleSpec> given_obstacles;  // given_obstacle lines
  std::vector<ObstacleAlert> general_alerts;  // general_alert lines
};

class ObstacleManager {
 public:
  explicit ObstacleManager(ObstacleManagerSettings settings);

  const ObstacleManagerSettings& settings() const { return m_settings; }
  void setOwnship(std::optional<double> x, std::optional<double> y);
  // False with `why` for a message refused (bad polygon, missing or too long duration).
  bool handleGivenObstacle(const std::string& text, double now, std::string& why);
  // "x=..,y=..,label=.." (key= for label). Counted as received, invalid or ignored.
  void handleTrackedFeature(const std::string& text, double now);
  // Replaces the requested alert (one at a time, as the original); false if unreadable.
  bool handleAlertRequest(const std::string& text);

  // OBM_CONNECT at start-up, so the obstacle simulator re-posts what it has.
  static Postings startupPostings();
  Postings iterate(double now);

  struct Record {
    XYPolygon poly;  // empty while a cluster has too few points
    enum class Source { Points, Mail, Config } source = Source::Points;
    double expires = -1;  // MOOS time a mail obstacle is forgotten (-1: never)
    PointCluster cluster;
    unsigned int version = 0;  // bumped on each change (and each GIVEN_OBSTACLE)
    double dist = -1;          // to ownship at the last iteration
    // Per alert (by update variable): whether in range at the last check, and the version
    // last announced (0: never).
    std::map<std::string, std::pair<bool, unsigned int>> alerted;
    bool viewed_in_range = false;
    unsigned int version_viewed = 0;
  };
  const std::map<std::string, Record>& obstacles() const { return m_obstacles; }
  const std::optional<ObstacleAlert>& requestedAlert() const { return m_request; }
  double alertRange() const { return m_request ? m_request->alert_range : m_settings.alert_range; }
  std::optional<double> navX() const { return m_nav_x; }
  std::optional<double> navY() const { return m_nav_y; }
  unsigned int pointsReceived() const { return m_points_received; }
  unsigned int pointsInvalid() const { return m_points_invalid; }
  unsigned int pointsIgnored() const { return m_points_ignored; }
  unsigned int clustersReleased() const { return m_clusters_released; }
  unsigned int clusterCount() const;
  double minDistEver() const { return m_min_dist_ever; }

 private:
  bool haveNav() const { return m_nav_x.has_value() && m_nav_y.has_value(); }
  void alertAll(const ObstacleAlert& alert, Postings& out);
  void postView(const std::string& label, Record& r, Postings& out);

  ObstacleManagerSettings m_settings;
  std::map<std::string, Record> m_obstacles;
  std::optional<ObstacleAlert> m_request;
  std::optional<double> m_nav_x, m_nav_y;
  unsigned int m_points_received = 0;
  unsigned int m_points_invalid = 0;
  unsigned int m_points_ignored = 0;
  unsigned int m_clusters_released = 0;
  double m_min_dist_ever = -1;
};
