// XYCommsPulse: a beam drawn from a source to a target position to show that information
// passed between two nodes (users guide 46.8.5, 95.5), posted as VIEW_COMMS_PULSE:
//   sx=109.63,sy=-60.06,tx=30.96,ty=-60.22,beam_width=7,duration=10,fill=0.35,
//   label=JAMES2IKE,edge_color=green,fill_color=red,time=2652414456.59,edge_size=1
// The fat end is the receiver; a viewer fades it out over `duration` seconds and replaces a
// pulse with the same label.
#pragma once

#include <optional>
#include <string>

class XYCommsPulse {
 public:
  XYCommsPulse() = default;
  XYCommsPulse(double sx, double sy, double tx, double ty)
      : m_sx(sx), m_sy(sy), m_tx(tx), m_ty(ty) {}

  void set_label(const std::string& s) { m_label = s; }
  void set_duration(double d) { m_duration = (d < 0) ? 0 : d; }
  void set_beam_width(double w) { m_beam_width = (w < 0) ? 0 : w; }
  void set_fill(double f) { m_fill = (f < 0) ? 0 : (f > 1) ? 1 : f; }
  // `which` is "fill" or "edge" (the guide's set_color("fill", "white")).
  void set_color(const std::string& which, const std::string& color);
  void set_edge_size(double s) { m_edge_size = s; }
  void set_time(double t) {
    m_time = t;
    m_time_set = true;
  }

  double get_sx() const { return m_sx; }
  double get_sy() const { return m_sy; }
  double get_tx() const { return m_tx; }
  double get_ty() const { return m_ty; }
  const std::string& get_label() const { return m_label; }
  double get_duration() const { return m_duration; }
  double get_beam_width() const { return m_beam_width; }
  double get_fill() const { return m_fill; }
  const std::string& get_fill_color() const { return m_fill_color; }
  const std::string& get_edge_color() const { return m_edge_color; }
  double get_edge_size() const { return m_edge_size; }  // negative: unset
  double get_time() const { return m_time; }
  bool time_set() const { return m_time_set; }

  std::string get_spec() const;

 private:
  double m_sx = 0;
  double m_sy = 0;
  double m_tx = 0;
  double m_ty = 0;
  std::string m_label;
  double m_duration = 3;  // seconds (guide 46.8.5)
  double m_beam_width = 10;
  double m_fill = 0.35;
  std::string m_fill_color;
  std::string m_edge_color;
  double m_edge_size = -1;
  double m_time = 0;
  bool m_time_set = false;
};

// Parses a get_spec() string; nothing without the four coordinates or with an unknown field.
std::optional<XYCommsPulse> stringToCommsPulse(const std::string& spec);
