#include "ZAIC_Base.h"

ZAIC_Base::ZAIC_Base(IvPDomain domain, std::string varname) : m_varname(varname) {
  int i = domain.getIndex(varname);
  if (i < 0) {
    fatal("variable '" + varname + "' is not in the domain");
    return;
  }
  // The tools evaluate every point of the variable; a variable this large is a mistake.
  if (domain.getVarPoints(i) > 10000000) {
    fatal("variable '" + varname + "' has more than 10,000,000 points");
    return;
  }
  m_domain.addDomain(varname, domain.getVarLow(i), domain.getVarHigh(i), domain.getVarPoints(i));
}

void ZAIC_Base::addWarning(const std::string& msg) {
  if (!m_warnings.empty()) m_warnings += " # ";
  m_warnings += msg;
}

bool ZAIC_Base::fatal(const std::string& msg) {
  addWarning(msg);
  m_state_ok = false;
  return false;
}
