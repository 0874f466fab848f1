#include "IvPFunction.h"

IvPFunction::IvPFunction(PDMap* pdmap) : m_pdmap(pdmap ? pdmap : new PDMap(IvPDomain())) {}

IvPFunction* IvPFunction::copy() const {
  auto* f = new IvPFunction(new PDMap(*m_pdmap));
  f->m_pwt = m_pwt;
  f->m_context = m_context;
  return f;
}

bool IvPFunction::evalIndexPoint(const std::vector<int>& point, double& value) const {
  return m_pdmap->evalPoint(point, value);
}

bool IvPFunction::evalPoint(const std::vector<double>& native, double& value) const {
  const IvPDomain& dom = getDomain();
  if (native.size() != dom.size()) return false;
  std::vector<int> idx(native.size());
  for (unsigned int d = 0; d < dom.size(); ++d)
    idx[d] = static_cast<int>(dom.getDiscreteVal(d, native[d]));
  return m_pdmap->evalPoint(idx, value);
}
