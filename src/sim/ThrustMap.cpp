#include "ThrustMap.h"

#include <cmath>

#include "MBUtils.h"

ThrustMap::ThrustMap() { m_pairs[100] = 5; }

void ThrustMap::clear() { m_pairs.clear(); }

bool ThrustMap::addPair(double thrust, double speed) {
  if (!std::isfinite(thrust) || !std::isfinite(speed)) return false;
  if (thrust < -100 || thrust > 100 || thrust == 0) return false;
  if (m_pairs.count(thrust)) return false;
  // Monotonic with the implied 0:0 and with the neighbours already present.
  if (thrust > 0 && speed < 0) return false;
  if (thrust < 0 && speed > 0) return false;
  auto above = m_pairs.upper_bound(thrust);
  if (above != m_pairs.end() && above->second < speed) {
    // A neighbour on the other side of zero is checked through 0:0 already.
    if (!(thrust < 0 && above->first > 0)) return false;
  }
  if (above != m_pairs.begin()) {
    auto below = std::prev(above);
    if (below->second > speed && !(thrust > 0 && below->first < 0)) return false;
  }
  m_pairs[thrust] = speed;
  return true;
}

bool ThrustMap::setFromString(const std::string& spec, unsigned int* pruned) {
  ThrustMap fresh;
  fresh.clear();
  fresh.m_reflect = m_reflect;
  unsigned int dropped = 0;
  for (const std::string& raw : parseString(stripQuotes(stripBlankEnds(spec)), ',')) {
    std::string elem = stripBlankEnds(raw);
    if (elem.empty()) continue;
    std::string t = biteStringX(elem, ':');
    double thrust = 0;
    double speed = 0;
    if (!setDoubleOnString(thrust, t) || !setDoubleOnString(speed, elem)) return false;
    // 0:0 is implied in every map, so stating it is not an error.
    if (thrust == 0 && speed == 0) continue;
    if (!fresh.addPair(thrust, speed)) ++dropped;
  }
  *this = fresh;
  if (pruned) *pruned = dropped;
  return true;
}

std::map<double, double> ThrustMap::effective() const {
  std::map<double, double> m = m_pairs;
  bool any_negative = false;
  for (const auto& [t, s] : m_pairs)
    if (t < 0) any_negative = true;
  if (m_reflect && !any_negative)
    for (const auto& [t, s] : m_pairs)
      if (t > 0) m[-t] = -s;
  m[0] = 0;
  // Missing domain ends take the speed of the closest configured point (0:0 at worst).
  if (!m.count(100)) m[100] = std::prev(m.end())->second;
  if (!m.count(-100)) m[-100] = m.begin()->second;
  return m;
}

double ThrustMap::getSpeedValue(double thrust) const {
  if (!std::isfinite(thrust)) return 0;
  if (thrust > 100) thrust = 100;
  if (thrust < -100) thrust = -100;
  const std::map<double, double> m = effective();
  auto hi = m.lower_bound(thrust);
  if (hi->first == thrust || hi == m.begin()) return hi->second;
  auto lo = std::prev(hi);
  const double frac = (thrust - lo->first) / (hi->first - lo->first);
  return lo->second + frac * (hi->second - lo->second);
}

double ThrustMap::getThrustValue(double speed) const {
  if (!std::isfinite(speed) || speed == 0) return 0;
  const std::map<double, double> m = effective();
  if (speed > 0) {
    // Walk up from 0:0 to the first segment whose end reaches the speed.
    auto prev = m.find(0.0);
    for (auto it = std::next(prev); it != m.end(); prev = it, ++it) {
      if (it->second >= speed) {
        if (it->second == prev->second) return prev->first;
        return prev->first +
               (speed - prev->second) / (it->second - prev->second) * (it->first - prev->first);
      }
    }
  } else {
    auto prev = std::make_reverse_iterator(std::next(m.find(0.0)));
    for (auto it = std::next(prev); it != m.rend(); prev = it, ++it) {
      if (it->second <= speed) {
        if (it->second == prev->second) return prev->first;
        return prev->first +
               (speed - prev->second) / (it->second - prev->second) * (it->first - prev->first);
      }
    }
  }
  // Beyond the reachable range: where the extreme speed is first reached.
  const double extreme = (speed > 0) ? std::prev(m.end())->second : m.begin()->second;
  if (extreme == 0) return 0;
  return getThrustValue(extreme);
}

std::string ThrustMap::getMapString() const {
  std::string s;
  for (const auto& [t, v] : effective()) {
    if (!s.empty()) s += ",";
    s += doubleToStringX(t, 3) + ":" + doubleToStringX(v, 3);
  }
  return s;
}
