#include <algorithm>
#include <cmath>
#include "AOF_SimpleWaypoint.h"
#include "AngleUtils.h"

using namespace std;

AOF_SimpleWaypoint::AOF_SimpleWaypoint(IvPDomain domain) : AOF(domain) {}

bool AOF_SimpleWaypoint::setParam(string param, double value)
{
  if(param == "desired_speed" && value >= 0) { m_desired_speed = value; m_speed_set = true; }
  else if(param == "osx") { m_osx = value; m_osx_set = true; }
  else if(param == "osy") { m_osy = value; m_osy_set = true; }
  else if(param == "ptx") { m_ptx = value; m_ptx_set = true; }
  else if(param == "pty") { m_pty = value; m_pty_set = true; }
  else
    return(false);
  return(true);
}

bool AOF_SimpleWaypoint::initialize()
{
  if(!m_osx_set || !m_osy_set || !m_ptx_set || !m_pty_set || !m_speed_set)
    return(false);
  int spd_ix = m_domain.getIndex("speed");
  if((m_domain.getIndex("course") < 0) || (spd_ix < 0))
    return(false);
  m_max_speed = m_domain.getVarHigh(spd_ix);
  if(m_max_speed <= 0)
    return(false);
  m_angle_to_wpt = relAng(m_osx, m_osy, m_ptx, m_pty);
  return(true);
}

double AOF_SimpleWaypoint::evalPoint(vector<double> point)
{
  double crs = extract("course", point);
  double spd = extract("speed", point);

  double delta = (crs - m_angle_to_wpt) * M_PI / 180.0;
  double closure = spd * cos(delta);      // (a) m/s toward the waypoint
  double detour  = spd * fabs(sin(delta)); // (b) m/s across the line to it

  // Each part in [0,1]; 1 is best.
  double closure_util = (closure + m_max_speed) / (m_max_speed + max(m_desired_speed, 1e-9));
  closure_util = min(1.0, max(0.0, closure_util));
  double detour_util = 1.0 - min(1.0, detour / m_max_speed);
  double spd_range = max(m_desired_speed, m_max_speed - m_desired_speed);
  double speed_util = 1.0 - min(1.0, fabs(spd - m_desired_speed) / max(spd_range, 1e-9));

  return(100.0 * (0.5 * closure_util + 0.2 * detour_util + 0.3 * speed_util));
}
