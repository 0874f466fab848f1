#include "XYObject.h"

#include "MBUtils.h"

void XYObject::set_vertex_size(double v) { m_vertex_size = (v < 0) ? 0 : v; }
void XYObject::set_edge_size(double v) { m_edge_size = (v < 0) ? 0 : v; }
void XYObject::set_fill_transparency(double v) {
  m_fill_transparency = (v < 0) ? 0 : (v > 1 ? 1 : v);
}

bool XYObject::set_param(const std::string& param, const std::string& value) {
  const std::string p = tolower(stripBlankEnds(param));
  const std::string v = stripBlankEnds(value);
  double d = 0;
  if (p == "label")
    m_label = v;
  else if (p == "msg")
    m_msg = v;
  else if (p == "type")
    m_type = v;
  else if (p == "source")
    m_source = v;
  else if (p == "vertex_color")
    m_vertex_color = v;
  else if (p == "edge_color")
    m_edge_color = v;
  else if (p == "label_color")
    m_label_color = v;
  else if (p == "fill_color")
    m_fill_color = v;
  else if (p == "active")
    return setBooleanOnString(m_active, v);
  else if (p == "time") {
    if (!setDoubleOnString(d, v)) return false;
    set_time(d);
  } else if (p == "vertex_size") {
    if (!setNonNegDoubleOnString(d, v)) return false;
    set_vertex_size(d);
  } else if (p == "edge_size") {
    if (!setNonNegDoubleOnString(d, v)) return false;
    set_edge_size(d);
  } else if (p == "fill_transparency") {
    if (!setNonNegDoubleOnString(d, v)) return false;
    set_fill_transparency(d);
  } else {
    return false;
  }
  return true;
}

std::string XYObject::get_spec_common() const {
  std::string s;
  auto add = [&s](const std::string& k, const std::string& v) {
    if (!v.empty()) s += "," + k + "=" + v;
  };
  add("label", m_label);
  add("label_color", m_label_color);
  add("msg", m_msg);
  add("type", m_type);
  add("source", m_source);
  if (m_time_set) add("time", doubleToStringX(m_time, 2));
  if (!m_active) add("active", "false");
  add("vertex_color", m_vertex_color);
  if (m_vertex_size >= 0) add("vertex_size", doubleToStringX(m_vertex_size, 3));
  add("edge_color", m_edge_color);
  if (m_edge_size >= 0) add("edge_size", doubleToStringX(m_edge_size, 3));
  add("fill_color", m_fill_color);
  if (m_fill_transparency >= 0) add("fill_transparency", doubleToStringX(m_fill_transparency, 3));
  return s;
}
