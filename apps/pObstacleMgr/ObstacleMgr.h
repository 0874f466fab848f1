// pObstacleMgr (users guide ch. 58/70): keeps the vehicle's obstacles from sensed points
// (TRACKED_FEATURE), GIVEN_OBSTACLE mail and given_obstacle lines, and alerts the helm's
// AvoidObstacle template (OBM_ALERT_REQUEST) so it spawns one behavior per obstacle in range.
// The rules are the ObstacleManager engine (src/obstacles).
#pragma once

#include <memory>

#include "AppCastingMOOSApp.h"
#include "ObstacleManager.h"

class ObstacleMgr : public AppCastingMOOSApp {
 public:
  ObstacleMgr();
  const ObstacleManager& manager() const { return *m_manager; }

 protected:
  bool OnStartUp() override;
  bool OnConnectToServer() override;
  bool OnNewMail(MOOSMSG_LIST& mail) override;
  bool Iterate() override;
  bool buildReport() override;

 private:
  void registerVariables();

  ObstacleManagerSettings m_settings;
  std::unique_ptr<ObstacleManager> m_manager;
  bool m_connect_posted = false;
};
