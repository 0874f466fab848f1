// The objective function behind the SimpleWaypoint behavior's Reflector option (users guide
// ch. 13.2.6). The guide shows only how it is used (Listing 13.7: constructed on the
// behavior's course x speed domain, setParam("desired_speed" | "osx" | "osy" | "ptx" |
// "pty", double), initialize()) and what it rates (Figure 49): (a) the rate of closure to
// the waypoint, (b) the rate of detour from the straight line to it and (c) the deviation
// from the desired speed. This class is our own implementation of that description.
#ifndef AOF_SIMPLE_WAYPOINT_HEADER
#define AOF_SIMPLE_WAYPOINT_HEADER

#include <string>
#include <vector>
#include "AOF.h"

class AOF_SimpleWaypoint : public AOF {
public:
  AOF_SimpleWaypoint(IvPDomain);
  ~AOF_SimpleWaypoint() {};

  using AOF::setParam;
  bool   setParam(std::string, double) override;
  bool   initialize() override;
  // 100 for heading straight at the waypoint at the desired speed, less the slower the
  // closure, the faster the detour and the farther the speed from the desired one.
  double evalPoint(std::vector<double>) override;

protected: // Configuration parameters
  double m_desired_speed = 0;
  double m_osx = 0;
  double m_osy = 0;
  double m_ptx = 0;
  double m_pty = 0;
  bool   m_osx_set = false, m_osy_set = false;
  bool   m_ptx_set = false, m_pty_set = false, m_speed_set = false;

protected: // Derived at initialize()
  double m_angle_to_wpt = 0;  // degrees, 0 = north, clockwise
  double m_max_speed = 0;
};

#endif
