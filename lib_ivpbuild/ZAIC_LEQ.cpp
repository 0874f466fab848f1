#include "ZAIC_LEQ.h"

double ZAIC_LEQ::utility(double x) const {
  if (x <= m_summit) return m_maxutil;
  if (m_basewidth > 0 && x < m_summit + m_basewidth)
    return m_minutil + (m_maxutil - m_minutil) * ((m_summit + m_basewidth - x) / m_basewidth);
  return m_minutil;
}
