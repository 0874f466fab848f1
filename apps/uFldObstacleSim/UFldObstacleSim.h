// uFldObstacleSim (users guide ch. 61): in the shoreside, reads the obstacle file and posts
// the obstacles (KNOWN_OBSTACLE, GIVEN_OBSTACLE, VIEW_POLYGON) or simulated sensor points
// per vehicle (TRACKED_FEATURE_<VNAME>), refreshing and regenerating them as configured. The
// rules are the ObstacleSimulator engine (src/obstacles).
#pragma once

#include <memory>

#include "AppCastingMOOSApp.h"
#include "ObstacleSimulator.h"

class UFldObstacleSim : public AppCastingMOOSApp {
 public:
  UFldObstacleSim();
  const ObstacleSimulator& simulator() const { return *m_sim; }

 protected:
  bool OnStartUp() override;
  bool OnConnectToServer() override;
  bool OnNewMail(MOOSMSG_LIST& mail) override;
  bool Iterate() override;
  bool buildReport() override;

 private:
  void registerVariables();

  ObstacleSimSettings m_settings;
  std::unique_ptr<ObstacleSimulator> m_sim;
  bool m_startup_posted = false;
};
