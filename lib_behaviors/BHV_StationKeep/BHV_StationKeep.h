// Keeps the vehicle at a station point (guide ch. 35): course toward the point with a
// speed that falls linearly from outer_speed at the outer radius to zero at the inner
// radius (transit_speed beyond), optionally in the passive mode that drifts until the
// hibernation radius is crossed. Posts the radii as VIEW_POLYGON circles and, in passive
// mode, PSKEEP_MODE.
#pragma once

#include <string>

#include "IvPBehavior.h"
#include "PassiveStationKeep.h"
#include "StationKeepSpeed.h"
#include "StationPoint.h"
#include "VisualHints.h"

class BHV_StationKeep : public IvPBehavior {
 public:
  explicit BHV_StationKeep(IvPDomain domain);
  bool setParam(std::string param, std::string value) override;
  IvPFunction* onRunState() override;
  void onIdleState() override;
  void onCompleteState() override;

 private:
  bool passive() const { return m_hibernation_radius > 0; }
  // A hibernation radius inside the inner one would seek while already on station.
  double hibernationRadius() const {
    return m_hibernation_radius > m_speed.inner_radius ? m_hibernation_radius
                                                       : m_speed.inner_radius;
  }
  IvPFunction* buildFunction(double osx, double osy, double sx, double sy, double speed);
  // The inner, outer and (passive mode) hibernation circles, erased when !active.
  void postCircles(bool active);
  void postCircle(const std::string& tag, double radius, bool active);

  StationKeepSpeed m_speed;
  StationPoint m_station;
  PassiveStationKeep m_passive;
  double m_hibernation_radius = -1;  // <= 0: passive mode off
  VisualHints m_hints;

  bool m_activated = false;  // since last entering the running state
  bool m_circles_shown = false;
  double m_sx = 0;  // the station point last used, for the circles
  double m_sy = 0;
};
