// ThrustMap: the thrust -> speed function of uSimMarineV22 (users guide 54.8), piecewise
// linear over the fixed domain [-100, 100] with 0:0 always included, plus its inverse.
#pragma once

#include <map>
#include <string>

class ThrustMap {
 public:
  // The guide's default (thrust_map = 100:5, thrust_reflect = false).
  ThrustMap();

  // Adds one pair, pruning as the guide prescribes: ignored outside [-100,100], at thrust 0,
  // for a thrust already mapped, or where it would make the map non-monotonic. Returns
  // whether it was kept.
  bool addPair(double thrust, double speed);
  // Replaces the map from "t:s, t:s, ..."; false (map unchanged) if any element does not
  // parse. Pruned pairs are not errors; `pruned` counts them (an explicit 0:0 is not one).
  bool setFromString(const std::string& spec, unsigned int* pruned = nullptr);
  // Mirror the positive side onto the negative one, unless negative pairs were given.
  void setReflect(bool reflect) { m_reflect = reflect; }
  void clear();

  double getSpeedValue(double thrust) const;
  // Lowest-magnitude thrust that reaches `speed` (plateaus resolve to their low end);
  // speeds beyond the map's range give the thrust where its extreme is first reached.
  double getThrustValue(double speed) const;

  bool reflect() const { return m_reflect; }
  // The effective map, including implied and reflected pairs: "-100:-3.2,...,100:4.8".
  std::string getMapString() const;

 private:
  // Full map with 0:0, implied end points and reflection applied.
  std::map<double, double> effective() const;

  std::map<double, double> m_pairs;  // as configured, after pruning (0 excluded)
  bool m_reflect = false;
};
