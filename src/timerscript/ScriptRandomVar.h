// A random-variable macro of a timer script (guide 48.4.2):
//   rand_var = varname=<name>, min=<v>, max=<v>, key=<at_start|at_reset|at_post>[, snap=<s>]
// Uniform over [min,max] by default. Our addition for the gaussian kind:
//   rand_var = varname=<name>, type=gaussian, mu=<mean>, sigma=<stddev>[, min=, max=, key=, snap=]
// where min/max, if given, clip the drawn value.
#pragma once

#include <optional>
#include <random>
#include <string>

class ScriptRandomVar {
 public:
  enum class Key { AtStart, AtReset, AtPost };
  enum class Type { Uniform, Gaussian };

  // nullopt with `why` naming what was expected.
  static std::optional<ScriptRandomVar> parse(const std::string& text, std::string& why);

  const std::string& name() const { return m_name; }
  Key key() const { return m_key; }
  Type type() const { return m_type; }
  std::string typeText() const { return m_type == Type::Uniform ? "uniform" : "gaussian"; }
  double min() const { return m_min; }
  double max() const { return m_max; }
  // "key=at_reset" plus "mu=.., sigma=.." for gaussians and "snap=.." when set.
  std::string parameters() const;

  // Draws a new value (snapped if configured).
  void draw(std::mt19937& rng);
  double value() const { return m_value; }
  // The value as a macro expands it: at most three decimals, trailing zeros dropped.
  std::string valueText() const;

 private:
  std::string m_name;
  Key m_key = Key::AtStart;
  Type m_type = Type::Uniform;
  double m_min = 0;
  double m_max = 1;
  bool m_has_min = false;
  bool m_has_max = false;
  double m_mu = 0;
  double m_sigma = 1;
  double m_snap = 0;
  double m_value = 0;
};
