// The shared interface of ZAIC_LEQ and ZAIC_HEQ (guide ch. 10.2): maximum utility on one
// side of a summit, an optional linear ramp of basewidth, minimum utility beyond.
#pragma once

#include <string>

#include "IvPFunction.h"
#include "ZAIC_Base.h"

class ZAIC_Threshold : public ZAIC_Base {
 public:
  ZAIC_Threshold(IvPDomain domain, std::string varname) : ZAIC_Base(domain, varname) {}

  // Clips to the domain with a warning; always returns true.
  bool setSummit(double summit);
  // min >= max is fatal.
  bool setMinMaxUtil(double min, double max);
  // Negative is fatal.
  bool setBaseWidth(double basewidth);

  double getSummit() const { return m_summit; }
  double getBaseWidth() const { return m_basewidth; }
  double getMinUtil() const { return m_minutil; }
  double getMaxUtil() const { return m_maxutil; }

  // New function (caller owns it) with two or three pieces; null after a fatal error.
  IvPFunction* extractIvPFunction();

 protected:
  virtual double utility(double x) const = 0;

  double m_summit = 0;
  double m_basewidth = 0;
  double m_minutil = 0;
  double m_maxutil = 100;
};
