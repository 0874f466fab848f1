// XYObject: the properties every geometric object shares (users guide 71.2): identity
// fields (label, msg, type, source, time) and rendering hints for viewers.
#pragma once

#include <string>

class XYObject {
 public:
  virtual ~XYObject() = default;

  void set_label(const std::string& s) { m_label = s; }
  void set_msg(const std::string& s) { m_msg = s; }
  void set_type(const std::string& s) { m_type = s; }
  void set_source(const std::string& s) { m_source = s; }
  void set_time(double t) {
    m_time = t;
    m_time_set = true;
  }
  void set_active(bool v) { m_active = v; }
  void set_vertex_size(double v);
  void set_edge_size(double v);
  void set_vertex_color(const std::string& s) { m_vertex_color = s; }
  void set_edge_color(const std::string& s) { m_edge_color = s; }
  void set_label_color(const std::string& s) { m_label_color = s; }
  void set_fill_color(const std::string& s) { m_fill_color = s; }
  void set_fill_transparency(double v);

  const std::string& get_label() const { return m_label; }
  const std::string& get_msg() const { return m_msg; }
  const std::string& get_type() const { return m_type; }
  const std::string& get_source() const { return m_source; }
  double get_time() const { return m_time; }
  bool time_set() const { return m_time_set; }
  bool active() const { return m_active; }
  double get_vertex_size() const { return m_vertex_size; }  // negative: unset
  double get_edge_size() const { return m_edge_size; }      // negative: unset
  const std::string& get_vertex_color() const { return m_vertex_color; }
  const std::string& get_edge_color() const { return m_edge_color; }
  const std::string& get_label_color() const { return m_label_color; }
  const std::string& get_fill_color() const { return m_fill_color; }
  double get_fill_transparency() const { return m_fill_transparency; }  // negative: unset

  // Applies one common param=value pair (case-insensitive name); false if the name is not a
  // common property or the value does not parse, so callers can try their own params.
  bool set_param(const std::string& param, const std::string& value);

  // The common properties that are set, as ",label=..,..." ready to append to a spec.
  std::string get_spec_common() const;

 protected:
  std::string m_label;
  std::string m_msg;
  std::string m_type;
  std::string m_source;
  double m_time = 0;
  bool m_time_set = false;
  bool m_active = true;
  double m_vertex_size = -1;
  double m_edge_size = -1;
  std::string m_vertex_color;
  std::string m_edge_color;
  std::string m_label_color;
  std::string m_fill_color;
  double m_fill_transparency = -1;
};
