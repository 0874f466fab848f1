// pMarinePIDV22: the helm-to-actuator controller. Reads DESIRED_HEADING/SPEED/DEPTH and
// NAV_HEADING/SPEED/DEPTH/PITCH, posts DESIRED_RUDDER/THRUST (and DESIRED_ELEVATOR with
// depth control) each iteration while the helm drives; when the helm parks, is overridden,
// or its inputs go stale it posts zeros once and then stays quiet.
#pragma once

#include <string>

#include "AppCastingMOOSApp.h"
#include "MarinePIDController.h"

class PMarinePID : public AppCastingMOOSApp {
 public:
  PMarinePID();

  const MarinePIDController& controller() const { return m_ctrl; }

 protected:
  bool OnStartUp() override;
  bool OnConnectToServer() override;
  bool OnNewMail(MOOSMSG_LIST& mail) override;
  bool Iterate() override;
  bool buildReport() override;

 private:
  void declareParams();
  void declareInterface();
  void registerVariables();
  void updateHelmDriving();

  MarinePIDController m_ctrl;
  MarinePIDConfig m_cfg;
  bool m_verbose = false;
  double m_sim_instability = 0;

  bool m_override = false;      // MOOS_MANUAL_OVERRIDE / MOOS_MANUAL_OVERIDE
  bool m_helm_state_ok = true;  // IVPHELM_STATE is DRIVE (true until one arrives)
  std::string m_helm_state = "unknown";
  bool m_was_commanding = false;
  ActuatorCommand m_last_cmd;
  std::string m_idle_reason;
  unsigned int m_posts = 0;
};
