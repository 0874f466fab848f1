#include "ZAIC_Threshold.h"

#include <algorithm>
#include <vector>

#include "OneVarFunction.h"

bool ZAIC_Threshold::setSummit(double summit) {
  m_summit = summit;
  if (stateOK() && (summit < low() || summit > high())) {
    m_summit = std::clamp(summit, low(), high());
    addWarning("summit " + std::to_string(summit) + " clipped to " + std::to_string(m_summit));
  }
  return true;
}

bool ZAIC_Threshold::setMinMaxUtil(double min, double max) {
  if (min >= max) return fatal("minutil must be less than maxutil");
  m_minutil = min;
  m_maxutil = max;
  return true;
}

bool ZAIC_Threshold::setBaseWidth(double basewidth) {
  if (basewidth < 0) return fatal("basewidth must be >= 0");
  m_basewidth = basewidth;
  return true;
}

IvPFunction* ZAIC_Threshold::extractIvPFunction() {
  if (!stateOK()) return nullptr;
  std::vector<double> values(points());
  for (int i = 0; i < points(); ++i) values[i] = utility(pointValue(i));
  return buildOneVarFunction(m_domain, values);
}
