#include "AOF.h"

double AOF::extract(const std::string& var, const std::vector<double>& point) const {
  int i = m_domain.getIndex(var);
  if (i < 0 || i >= static_cast<int>(point.size())) return 0;
  return point[i];
}
