#include "ZAIC_PEAK.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "OneVarFunction.h"

ZAIC_PEAK::ZAIC_PEAK(IvPDomain domain, std::string varname)
    : ZAIC_Base(domain, varname), m_comps(1) {}

bool ZAIC_PEAK::checkIndex(int index, const char* setter) {
  if (index >= 0 && index < static_cast<int>(m_comps.size())) return true;
  return fatal(std::string(setter) + ": no component with index " + std::to_string(index));
}

bool ZAIC_PEAK::setSummit(double val, int index) {
  if (!checkIndex(index, "setSummit")) return false;
  Component& c = m_comps[index];
  c.requested_summit = val;
  c.summit = val;
  if (stateOK() && (val < low() || val > high())) {
    c.summit = std::clamp(val, low(), high());
    addWarning("summit " + std::to_string(val) + " clipped to " + std::to_string(c.summit));
  }
  return true;
}

bool ZAIC_PEAK::setPeakWidth(double val, int index) {
  if (!checkIndex(index, "setPeakWidth")) return false;
  if (val < 0) return fatal("peakwidth must be >= 0");
  m_comps[index].peakwidth = val;
  return true;
}

bool ZAIC_PEAK::setBaseWidth(double val, int index) {
  if (!checkIndex(index, "setBaseWidth")) return false;
  if (val < 0) return fatal("basewidth must be >= 0");
  m_comps[index].basewidth = val;
  return true;
}

bool ZAIC_PEAK::setSummitDelta(double val, int index) {
  if (!checkIndex(index, "setSummitDelta")) return false;
  if (val < 0) return fatal("summitdelta must be >= 0");
  Component& c = m_comps[index];
  c.summitdelta = val;
  if (val > c.maxutil - c.minutil) {
    c.summitdelta = c.maxutil - c.minutil;
    addWarning("summitdelta clipped to maxutil-minutil");
  }
  return true;
}

bool ZAIC_PEAK::setMinMaxUtil(double min, double max, int index) {
  if (!checkIndex(index, "setMinMaxUtil")) return false;
  if (min >= max) return fatal("minutil must be less than maxutil");
  Component& c = m_comps[index];
  c.minutil = min;
  c.maxutil = max;
  if (c.summitdelta > max - min) {
    c.summitdelta = max - min;
    addWarning("summitdelta clipped to maxutil-minutil");
  }
  return true;
}

bool ZAIC_PEAK::setParams(double summit, double peakwidth, double basewidth, double summitdelta,
                          double minutil, double maxutil, int index) {
  // Utilities first, so that the summitdelta clip uses the new range.
  bool ok = setMinMaxUtil(minutil, maxutil, index);
  ok = setSummit(summit, index) && ok;
  ok = setPeakWidth(peakwidth, index) && ok;
  ok = setBaseWidth(basewidth, index) && ok;
  ok = setSummitDelta(summitdelta, index) && ok;
  return ok;
}

int ZAIC_PEAK::addComponent() {
  m_comps.emplace_back();
  return static_cast<int>(m_comps.size()) - 1;
}

double ZAIC_PEAK::getParam(const std::string& param, int index) const {
  if (index < 0 || index >= static_cast<int>(m_comps.size())) return 0;
  const Component& c = m_comps[index];
  if (param == "summit") return c.summit;
  if (param == "peakwidth") return c.peakwidth;
  if (param == "basewidth") return c.basewidth;
  if (param == "summitdelta") return c.summitdelta;
  if (param == "minutil") return c.minutil;
  if (param == "maxutil") return c.maxutil;
  return 0;
}

double ZAIC_PEAK::summitDistance(double x, double summit) const {
  double dist = std::fabs(x - summit);
  if (m_value_wrap) {
    // The domain closes into a circle one step past its high end (0..359 for headings).
    const double circle = high() - low() + m_domain.getVarDelta(0);
    if (circle > 0) {
      dist = std::fmod(dist, circle);
      dist = std::min(dist, circle - dist);
    }
  }
  return dist;
}

double ZAIC_PEAK::utility(const Component& c, double x) const {
  const double dist = summitDistance(x, c.requested_summit);
  const double p = c.peakwidth, b = c.basewidth;
  // A point within rounding distance of the summit is the summit.
  if (dist <= 1e-9 * std::max(1.0, std::fabs(c.requested_summit))) return c.maxutil;
  if (dist <= p) return c.maxutil - c.summitdelta * (dist / p);
  if (dist <= p + b)
    return c.minutil + (c.maxutil - c.minutil - c.summitdelta) * ((p + b - dist) / b);
  return c.minutil;
}

IvPFunction* ZAIC_PEAK::extractIvPFunction(bool maxval) {
  if (!stateOK()) return nullptr;
  const int n = points();
  std::vector<double> total(n, 0.0);
  for (size_t k = 0; k < m_comps.size(); ++k) {
    const Component& c = m_comps[k];
    std::vector<double> u(n);
    bool any_above_min = false;
    for (int i = 0; i < n; ++i) {
      u[i] = utility(c, pointValue(i));
      any_above_min = any_above_min || u[i] > c.minutil;
    }
    if (m_summit_insist && !any_above_min) {
      int nearest = 0;
      double best = std::numeric_limits<double>::infinity();
      for (int i = 0; i < n; ++i) {
        double d = summitDistance(pointValue(i), c.requested_summit);
        if (d < best) {
          best = d;
          nearest = i;
        }
      }
      u[nearest] = c.maxutil;
    }
    for (int i = 0; i < n; ++i)
      total[i] = (k == 0) ? u[i] : (maxval ? std::max(total[i], u[i]) : total[i] + u[i]);
  }
  return buildOneVarFunction(m_domain, total);
}
