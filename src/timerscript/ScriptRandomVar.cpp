#include "ScriptRandomVar.h"

#include <algorithm>
#include <cmath>

#include "MBUtils.h"

namespace {

bool number(const std::string& key, const std::string& text, double& out, std::string& why) {
  if (isNumber(text, false) && setDoubleOnString(out, text)) return true;
  why = key + " must be a number, got '" + text + "'";
  return false;
}

}  // namespace

std::optional<ScriptRandomVar> ScriptRandomVar::parse(const std::string& text,
                                                      std::string& why) {
  ScriptRandomVar var;
  for (const std::string& field : parseString(text, ',')) {
    std::string value = field;
    const std::string key = tolower(biteStringX(value, '='));
    bool ok = true;
    if (key == "varname") {
      var.m_name = value;
    } else if (key == "min") {
      ok = number(key, value, var.m_min, why);
      var.m_has_min = true;
    } else if (key == "max") {
      ok = number(key, value, var.m_max, why);
      var.m_has_max = true;
    } else if (key == "mu") {
      ok = number(key, value, var.m_mu, why);
    } else if (key == "sigma") {
      ok = number(key, value, var.m_sigma, why) && var.m_sigma >= 0;
      if (!ok && why.empty()) why = "sigma must not be negative";
    } else if (key == "snap") {
      ok = number(key, value, var.m_snap, why) && var.m_snap >= 0;
      if (!ok && why.empty()) why = "snap must not be negative";
    } else if (key == "key") {
      const std::string k = tolower(value);
      if (k == "at_start") var.m_key = Key::AtStart;
      else if (k == "at_reset") var.m_key = Key::AtReset;
      else if (k == "at_post") var.m_key = Key::AtPost;
      else why = "key must be at_start, at_reset or at_post, got '" + value + "'", ok = false;
    } else if (key == "type") {
      const std::string t = tolower(value);
      if (t == "uniform") var.m_type = Type::Uniform;
      else if (t == "gaussian") var.m_type = Type::Gaussian;
      else why = "type must be uniform or gaussian, got '" + value + "'", ok = false;
    } else {
      why = "unknown rand_var field '" + stripBlankEnds(field) +
            "' (expected varname, min, max, key, snap, type, mu, sigma)";
      ok = false;
    }
    if (!ok) return std::nullopt;
  }
  if (var.m_name.empty() || strContainsWhite(var.m_name)) {
    why = "expected varname=<name>";
    return std::nullopt;
  }
  if (var.m_type == Type::Uniform && (!var.m_has_min || !var.m_has_max)) {
    why = "a uniform rand_var needs min= and max=";
    return std::nullopt;
  }
  if (var.m_has_min && var.m_has_max && var.m_min > var.m_max) {
    why = "min must not exceed max";
    return std::nullopt;
  }
  return var;
}

std::string ScriptRandomVar::parameters() const {
  std::string text = "key=";
  text += m_key == Key::AtStart ? "at_start" : m_key == Key::AtReset ? "at_reset" : "at_post";
  if (m_type == Type::Gaussian)
    text += ", mu=" + doubleToStringX(m_mu) + ", sigma=" + doubleToStringX(m_sigma);
  if (m_snap > 0) text += ", snap=" + doubleToStringX(m_snap);
  return text;
}

void ScriptRandomVar::draw(std::mt19937& rng) {
  if (m_type == Type::Uniform) {
    m_value = std::uniform_real_distribution<double>(m_min, m_max)(rng);
  } else {
    m_value = std::normal_distribution<double>(m_mu, m_sigma)(rng);
    if (m_has_min) m_value = std::max(m_value, m_min);
    if (m_has_max) m_value = std::min(m_value, m_max);
  }
  if (m_snap > 0) m_value = std::round(m_value / m_snap) * m_snap;
}

std::string ScriptRandomVar::valueText() const { return doubleToStringX(m_value, 3); }
