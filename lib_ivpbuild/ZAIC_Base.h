// What the ZAIC tools share: the one domain variable they build over and the error model.
#pragma once

#include <string>

#include "IvPDomain.h"

// Construction with a variable missing from the domain (or with over 10 million points) is
// fatal. A fatal error can never be
// undone: stateOK() stays false and extraction yields null. Warnings (fatal or not)
// accumulate in getWarnings(); a non-empty string alone does not mean the state is bad.
class ZAIC_Base {
 public:
  ZAIC_Base(IvPDomain domain, std::string varname);
  virtual ~ZAIC_Base() = default;

  std::string getWarnings() const { return m_warnings; }
  bool stateOK() const { return m_state_ok; }

 protected:
  void addWarning(const std::string& msg);
  // Records a fatal error and returns false, for `return fatal("...");` in setters.
  bool fatal(const std::string& msg);
  // The variable's native value at point index i.
  double pointValue(int i) const { return m_domain.getVal(0, i); }
  int points() const { return static_cast<int>(m_domain.getVarPoints(0)); }
  double low() const { return m_domain.getVarLow(0); }
  double high() const { return m_domain.getVarHigh(0); }

  IvPDomain m_domain;  // the one-variable sub-domain the function is built over
  std::string m_varname;

 private:
  std::string m_warnings;
  bool m_state_ok = true;
};
