// A dynamic rider of the node report (users guide 52.2.3): the value of a MOOS variable
// added to reports under its own field name, as often as its policy says.
//   rider = var=ENGINE_TEMP, rfid=ETMP, policy=always|updated|<N>|updated+<N>, prec=2
#pragma once

#include <optional>
#include <string>

class NodeRider {
 public:
  // Nothing if the spec lacks var= or rfid=, or has a bad policy/precision/field.
  static std::optional<NodeRider> fromSpec(const std::string& spec, std::string& why);

  const std::string& var() const { return m_var; }
  const std::string& field() const { return m_rfid; }

  void setValue(double v);
  void setValue(const std::string& v);
  // Whether this report should carry the rider; marks it included if so.
  bool include(double now);
  const std::string& value() const { return m_value; }

 private:
  std::string m_var;
  std::string m_rfid;
  bool m_on_update = false;  // include whenever the value changed
  double m_period = -1;      // include at least this often (s); < 0: no periodic inclusion
  bool m_always = true;
  int m_prec = -1;  // digits after the decimal point; -1: as received
  std::string m_value;
  bool m_has_value = false;
  bool m_updated = false;
  double m_last_included = -1;
};
