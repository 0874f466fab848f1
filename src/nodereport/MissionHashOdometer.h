// pNodeReporter's odometry per mission hash (users guide 52.8): the farthest distance from
// where the vehicle was when a MISSION_HASH arrived, reported as PNR_MHASH whenever it
// reaches a new maximum at one-decimal resolution.
#pragma once

#include <optional>
#include <string>

class MissionHashOdometer {
 public:
  // "mhash=221119-1255K-NEAR-MILK,utc=1668880538.69"; false if it has no mhash.
  bool onMissionHash(const std::string& value);
  // The PNR_MHASH value to post after this position, if the extent grew.
  std::optional<std::string> onPosition(double x, double y);
  const std::string& hash() const { return m_hash; }

 private:
  std::string m_hash;
  bool m_have_start = false;
  double m_start_x = 0;
  double m_start_y = 0;
  // The guide's log shows the extent carrying over a hash change (10.6 -> 12.1), so it is
  // kept, as is the odometer's starting point.
  double m_max_extent = 0;
  std::string m_last_posted;
};
