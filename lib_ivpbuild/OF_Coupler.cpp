#include "OF_Coupler.h"

namespace {

// One piece per pair of input pieces; beyond this the result is too big to be useful.
constexpr double kMaxPieces = 5e6;

}  // namespace

bool OF_Coupler::setNormalRange(double min, double max) {
  if (!(min < max)) {
    m_warnings += "normal range needs min < max # ";
    return false;
  }
  m_normalize = true;
  m_norm_min = min;
  m_norm_max = max;
  return true;
}

IvPFunction* OF_Coupler::couple(IvPFunction* ipf_a, IvPFunction* ipf_b, double wt_a, double wt_b) {
  if (ipf_a) m_owned.emplace_back(ipf_a);
  if (ipf_b) m_owned.emplace_back(ipf_b);
  if (!ipf_a || !ipf_b) {
    m_warnings += "couple: null input function # ";
    return nullptr;
  }
  const IvPDomain& da = ipf_a->getDomain();
  const IvPDomain& db = ipf_b->getDomain();
  IvPDomain dom = da;
  for (unsigned int v = 0; v < db.size(); ++v)
    if (!dom.addDomain(db.getVarName(v), db.getVarLow(v), db.getVarHigh(v), db.getVarPoints(v),
                       db.getVarOptional(v))) {
      m_warnings += "couple: both functions use variable " + db.getVarName(v) + " # ";
      return nullptr;
    }
  const PDMap& ma = *ipf_a->getPDMap();
  const PDMap& mb = *ipf_b->getPDMap();
  if (ma.size() == 0 || mb.size() == 0) {
    m_warnings += "couple: input function has no pieces # ";
    return nullptr;
  }
  if (static_cast<double>(ma.size()) * mb.size() > kMaxPieces) {
    m_warnings += "couple: the product would have more than 5,000,000 pieces # ";
    return nullptr;
  }
  const int na = static_cast<int>(da.size()), nb = static_cast<int>(db.size());
  const int dim = na + nb;

  // The sum is separable, so its extremes are the sums of the weighted inputs' extremes.
  auto wmax = [](const PDMap& m, double w) { return w >= 0 ? w * m.getMaxWT() : w * m.getMinWT(); };
  auto wmin = [](const PDMap& m, double w) { return w >= 0 ? w * m.getMinWT() : w * m.getMaxWT(); };
  const double lo = wmin(ma, wt_a) + wmin(mb, wt_b);
  const double hi = wmax(ma, wt_a) + wmax(mb, wt_b);
  double scale = 1, shift = 0;  // result = scale * raw + shift
  if (m_normalize) {
    if (hi > lo) {
      scale = (m_norm_max - m_norm_min) / (hi - lo);
      shift = m_norm_min - scale * lo;
    } else {
      scale = 0;
      shift = m_norm_max;
    }
  }

  auto* map = new PDMap(dom);
  map->reserve(static_cast<size_t>(ma.size()) * mb.size());
  for (const IvPBox& a : ma.boxes())
    for (const IvPBox& b : mb.boxes()) {
      IvPBox box(dim);
      for (int d = 0; d < na; ++d) {
        box.setPTS(d, a.pt(d, 0), a.pt(d, 1));
        box.setWT(d, scale * wt_a * a.wt(d));
      }
      for (int d = 0; d < nb; ++d) {
        box.setPTS(na + d, b.pt(d, 0), b.pt(d, 1));
        box.setWT(na + d, scale * wt_b * b.wt(d));
      }
      box.setWT(dim, scale * (wt_a * a.wt(na) + wt_b * b.wt(nb)) + shift);
      map->addBox(std::move(box));
    }
  map->updateGrid();
  return new IvPFunction(map);
}
