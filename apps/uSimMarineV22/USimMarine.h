// uSimMarineV22 (users guide ch. 54): reads DESIRED_THRUST/RUDDER/ELEVATOR, propagates the
// vehicle with MarineSimModel each iteration and posts <prefix>X, Y, LAT, LONG, HEADING,
// SPEED, DEPTH, YAW, ... (prefix USM_ by default; missions often set NAV).
#pragma once

#include <string>
#include <vector>

#include "AppCastingMOOSApp.h"
#include "ExternalDrift.h"
#include "MOOSGeodesy.h"
#include "MarineSimModel.h"
#include "Wormhole.h"

class USimMarine : public AppCastingMOOSApp {
 public:
  // uSimMarine and uSimMarineV22 differ in how the rudder turns the vehicle.
  explicit USimMarine(SimGeneration generation = SimGeneration::V22);

  const MarineSimModel& model() const { return m_model; }
  const std::string& prefix() const { return m_prefix; }

 protected:
  bool OnStartUp() override;
  bool OnConnectToServer() override;
  bool OnNewMail(MOOSMSG_LIST& mail) override;
  bool Iterate() override;
  bool buildReport() override;

 private:
  void declareParams();
  // `old_name` (with a deprecation warning at start-up) for the parameter `name`.
  void declareOldName(const std::string& old_name, const std::string& name);
  void declareInterface();
  void registerVariables();
  void handleMail(const CMOOSMsg& msg);
  void postState();
  void postState(const std::string& prefix);
  Wormhole& wormholeFor(const std::string& tag);

  MarineSimModel m_model;
  MarineSimParams m_params;
  VehicleState m_start;
  ExternalDrift m_drift;
  Actuators m_act;
  std::vector<Wormhole> m_wormholes;
  CMOOSGeodesy m_geodesy;
  bool m_geo_ok = false;

  std::string m_prefix = "USM_";
  std::string m_thrust_map_spec;
  bool m_thrust_reflect = false;
  double m_thrust_factor = 20;
  double m_water_depth = 0;  // 0 = unknown: no <prefix>ALTITUDE
  bool m_paused = false;
  bool m_dual_state = false;
  std::string m_current_field;

  double m_last_update = -1;
  unsigned int m_reset_count = 0;
  unsigned int m_wormhole_trips = 0;
  std::string m_last_drift_summary;
  std::vector<std::string> m_old_names_used;  // "force_x -> drift_x"
};
