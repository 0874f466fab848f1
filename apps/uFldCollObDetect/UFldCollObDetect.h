// uFldCollObDetect (named, not documented, by the guide; inferred from the Bo-Alpha mission
// and the original's log, docs/ufldcollobdetect.md): in the shoreside, watches every vehicle
// (NODE_REPORT) against the ground-truth obstacles (KNOWN_OBSTACLE) and rates each
// encounter by its least distance, posting the configured flags (the OB_TOTAL_* variables
// pMissionEval grades on). The rules are the ObstacleEncounters engine (src/obstacles).
#pragma once

#include <memory>

#include "AppCastingMOOSApp.h"
#include "ObstacleEncounters.h"

class UFldCollObDetect : public AppCastingMOOSApp {
 public:
  UFldCollObDetect();
  const ObstacleEncounters& detector() const { return *m_detector; }

 protected:
  bool OnStartUp() override;
  bool OnConnectToServer() override;
  bool OnNewMail(MOOSMSG_LIST& mail) override;
  bool Iterate() override;
  bool buildReport() override;

 private:
  void registerVariables();

  ObstacleEncounterSettings m_settings;
  std::unique_ptr<ObstacleEncounters> m_detector;
};
