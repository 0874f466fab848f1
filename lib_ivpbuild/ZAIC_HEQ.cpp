#include "ZAIC_HEQ.h"

double ZAIC_HEQ::utility(double x) const {
  if (x >= m_summit) return m_maxutil;
  if (m_basewidth > 0 && x > m_summit - m_basewidth)
    return m_minutil + (m_maxutil - m_minutil) * ((x - (m_summit - m_basewidth)) / m_basewidth);
  return m_minutil;
}
