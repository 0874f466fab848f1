#include "IvPDomain.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace {

bool nearlyEqual(double a, double b) {
  return std::fabs(a - b) <= 1e-9 * std::max({1.0, std::fabs(a), std::fabs(b)});
}

}  // namespace

bool IvPDomain::addDomain(const std::string& name, double low, double high, unsigned int points,
                          bool optional) {
  if (name.empty() || hasDomain(name) || !std::isfinite(low) || !std::isfinite(high)) return false;
  if (low > high || points == 0 || (points == 1 && low != high)) return false;
  // Pieces hold point indices as int.
  if (points > static_cast<unsigned int>(std::numeric_limits<int>::max())) return false;
  Var v;
  v.name = name;
  v.low = low;
  v.high = high;
  v.points = points;
  v.delta = (points > 1) ? (high - low) / (points - 1) : 0.0;
  v.optional = optional;
  m_vars.push_back(v);
  return true;
}

int IvPDomain::getIndex(const std::string& name) const {
  for (size_t i = 0; i < m_vars.size(); ++i)
    if (m_vars[i].name == name) return static_cast<int>(i);
  return -1;
}

std::string IvPDomain::getVarName(unsigned int i) const {
  return i < m_vars.size() ? m_vars[i].name : "";
}
double IvPDomain::getVarLow(unsigned int i) const { return i < m_vars.size() ? m_vars[i].low : 0; }
double IvPDomain::getVarHigh(unsigned int i) const {
  return i < m_vars.size() ? m_vars[i].high : 0;
}
double IvPDomain::getVarDelta(unsigned int i) const {
  return i < m_vars.size() ? m_vars[i].delta : 0;
}
unsigned int IvPDomain::getVarPoints(unsigned int i) const {
  return i < m_vars.size() ? m_vars[i].points : 0;
}
bool IvPDomain::getVarOptional(unsigned int i) const {
  return i < m_vars.size() && m_vars[i].optional;
}

bool IvPDomain::setVarOptional(const std::string& name, bool optional) {
  int i = getIndex(name);
  if (i < 0) return false;
  m_vars[i].optional = optional;
  return true;
}

double IvPDomain::getVal(unsigned int i, int index) const {
  if (i >= m_vars.size()) return 0;
  const Var& v = m_vars[i];
  index = std::clamp(index, 0, static_cast<int>(v.points) - 1);
  // The last point is returned exactly so that `high` survives the round trip.
  if (index == static_cast<int>(v.points) - 1) return v.high;
  return v.low + index * v.delta;
}

unsigned int IvPDomain::getDiscreteVal(unsigned int i, double value, int snap) const {
  if (i >= m_vars.size() || m_vars[i].points <= 1 || !std::isfinite(value)) return 0;
  const Var& v = m_vars[i];
  double pos = (value - v.low) / v.delta;
  // A tiny tolerance keeps values like 0.3/0.1 from landing one index short.
  double k = 0;
  if (snap == 0)
    k = std::floor(pos + 1e-9);
  else if (snap == 2)
    k = std::ceil(pos - 1e-9);
  else
    k = std::floor(pos + 0.5 + 1e-9);
  k = std::clamp(k, 0.0, static_cast<double>(v.points - 1));
  return static_cast<unsigned int>(k);
}

double IvPDomain::getTotalPts() const {
  if (m_vars.empty()) return 0;
  double total = 1;
  for (const Var& v : m_vars) total *= v.points;
  return total;
}

bool IvPDomain::sameVar(unsigned int i, const IvPDomain& other, unsigned int j) const {
  if (i >= m_vars.size() || j >= other.m_vars.size()) return false;
  const Var& a = m_vars[i];
  const Var& b = other.m_vars[j];
  return a.name == b.name && a.points == b.points && nearlyEqual(a.low, b.low) &&
         nearlyEqual(a.high, b.high);
}

bool IvPDomain::operator==(const IvPDomain& other) const {
  if (m_vars.size() != other.m_vars.size()) return false;
  for (unsigned int i = 0; i < m_vars.size(); ++i)
    if (!sameVar(i, other, i) || m_vars[i].optional != other.m_vars[i].optional) return false;
  return true;
}
