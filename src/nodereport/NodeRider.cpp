#include "NodeRider.h"

#include "MBUtils.h"

std::optional<NodeRider> NodeRider::fromSpec(const std::string& spec, std::string& why) {
  NodeRider r;
  for (const std::string& raw : parseString(spec, ',')) {
    std::string rest = stripBlankEnds(raw);
    if (rest.empty()) continue;
    const std::string p = tolower(biteStringX(rest, '='));
    if (p == "var")
      r.m_var = rest;
    else if (p == "rfid")
      r.m_rfid = rest;
    else if (p == "prec") {
      if (!setIntOnString(r.m_prec, rest) || r.m_prec < 0) {
        why = "prec must be a non-negative integer";
        return std::nullopt;
      }
    } else if (p == "policy") {
      std::string pol = tolower(rest);
      r.m_always = false;
      if (pol == "always") {
        r.m_always = true;
      } else if (pol == "updated") {
        r.m_on_update = true;
      } else {
        if (strBegins(pol, "updated+")) {
          r.m_on_update = true;
          pol = pol.substr(8);
        }
        if (!setPosDoubleOnString(r.m_period, pol)) {
          why = "policy must be always, updated, <secs> or updated+<secs>";
          return std::nullopt;
        }
      }
    } else {
      why = "unknown rider component: " + p;
      return std::nullopt;
    }
  }
  if (r.m_var.empty() || r.m_rfid.empty() || strContainsWhite(r.m_rfid)) {
    why = "a rider needs var= and rfid=";
    return std::nullopt;
  }
  return r;
}

void NodeRider::setValue(double v) {
  setValue(m_prec >= 0 ? doubleToString(v, m_prec) : doubleToStringX(v, 6));
}

void NodeRider::setValue(const std::string& v) {
  if (!m_has_value || v != m_value) m_updated = true;
  m_value = v;
  m_has_value = true;
}

bool NodeRider::include(double now) {
  if (!m_has_value) return false;
  bool yes = m_always;
  if (m_on_update && m_updated) yes = true;
  if (m_period > 0 && (m_last_included < 0 || now - m_last_included >= m_period)) yes = true;
  if (yes) {
    m_updated = false;
    m_last_included = now;
  }
  return yes;
}
