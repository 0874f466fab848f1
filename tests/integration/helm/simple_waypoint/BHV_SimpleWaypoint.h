// The guide's SimpleWaypoint behavior (users guide ch. 13, Listing 13.1), as printed.
#ifndef BHV_SIMPLE_WAYPOINT_HEADER
#define BHV_SIMPLE_WAYPOINT_HEADER

#include <string>
#include "IvPBehavior.h"
#include "XYPoint.h"

class BHV_SimpleWaypoint : public IvPBehavior {
public:
  BHV_SimpleWaypoint(IvPDomain);
  ~BHV_SimpleWaypoint() {};

  bool         setParam(std::string, std::string);
  void         onIdleState();
  IvPFunction* onRunState();

protected:
  void         postViewPoint(bool viewable=true);
  IvPFunction* buildFunctionWithZAIC();
  IvPFunction* buildFunctionWithReflector();

protected: // Configuration parameters
  double       m_arrival_radius;
  XYPoint      m_nextpt;
  double       m_desired_speed;
  std::string  m_ipf_type;

protected: // State variables
  double       m_osx;
  double       m_osy;
};

extern "C" {
  IvPBehavior * createBehavior(std::string name, IvPDomain domain)
  {return new BHV_SimpleWaypoint(domain);}
}
#endif
