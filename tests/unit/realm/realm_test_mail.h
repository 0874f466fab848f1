// Messages as a MOOSDB would deliver them to pRealm, for the realm tests.
#pragma once

#include <string>

#include "MOOSMsg.h"

inline CMOOSMsg realmMail(const std::string& var, const std::string& value,
                          const std::string& source, double time,
                          const std::string& community = "ben") {
  CMOOSMsg m(MOOS_NOTIFY, var, value, time);
  m.SetSource(source);
  m.m_sOriginatingCommunity = community;
  return m;
}

inline CMOOSMsg realmMail(const std::string& var, double value, const std::string& source,
                          double time, const std::string& community = "ben") {
  CMOOSMsg m(MOOS_NOTIFY, var, value, time);
  m.SetSource(source);
  m.m_sOriginatingCommunity = community;
  return m;
}

// Two apps as the guide's realmcast example has them (68.4.1).
inline const char* kProxSummary =
    "pProxonoi=APPCAST_REQ:NAV_X:NAV_Y:NODE_REPORT:PROX_CLEAR&APPCAST:PPROXONOI_ITER_GAP:"
    "PROXONOI_PID,uSimMarineX=NAV_X:DESIRED_THRUST&NAV_X:NAV_Y";
