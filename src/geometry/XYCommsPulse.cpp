#include "XYCommsPulse.h"

#include <map>
#include <utility>
#include <vector>

#include "MBUtils.h"

void XYCommsPulse::set_color(const std::string& which, const std::string& color) {
  if (tolower(which) == "fill")
    m_fill_color = color;
  else if (tolower(which) == "edge")
    m_edge_color = color;
}

std::string XYCommsPulse::get_spec() const {
  std::string s = "sx=" + doubleToStringX(m_sx, 2) + ",sy=" + doubleToStringX(m_sy, 2) +
                  ",tx=" + doubleToStringX(m_tx, 2) + ",ty=" + doubleToStringX(m_ty, 2) +
                  ",beam_width=" + doubleToStringX(m_beam_width, 2) +
                  ",duration=" + doubleToStringX(m_duration, 2) +
                  ",fill=" + doubleToStringX(m_fill, 2);
  if (!m_label.empty()) s += ",label=" + m_label;
  if (!m_edge_color.empty()) s += ",edge_color=" + m_edge_color;
  if (!m_fill_color.empty()) s += ",fill_color=" + m_fill_color;
  if (m_time_set) s += ",time=" + doubleToString(m_time, 2);
  if (m_edge_size >= 0) s += ",edge_size=" + doubleToStringX(m_edge_size, 2);
  return s;
}

std::optional<XYCommsPulse> stringToCommsPulse(const std::string& spec) {
  std::vector<std::pair<std::string, std::string>> fields;
  std::map<std::string, double> coords;
  for (const std::string& raw : parseString(spec, ',')) {
    std::string value = removeWhite(raw);
    if (value.empty()) continue;
    const std::string key = tolower(biteString(value, '='));
    double d = 0;
    if (key == "sx" || key == "sy" || key == "tx" || key == "ty") {
      if (!setDoubleOnString(d, value)) return std::nullopt;
      coords[key] = d;
    } else {
      fields.emplace_back(key, value);
    }
  }
  if (coords.size() != 4) return std::nullopt;
  XYCommsPulse p(coords["sx"], coords["sy"], coords["tx"], coords["ty"]);
  for (const auto& [key, value] : fields) {
    double d = 0;
    const bool num = setDoubleOnString(d, value);
    if (key == "label")
      p.set_label(value);
    else if (key == "edge_color")
      p.set_color("edge", value);
    else if (key == "fill_color")
      p.set_color("fill", value);
    else if (key == "beam_width" && num)
      p.set_beam_width(d);
    else if (key == "duration" && num)
      p.set_duration(d);
    else if (key == "fill" && num)
      p.set_fill(d);
    else if (key == "time" && num)
      p.set_time(d);
    else if (key == "edge_size" && num)
      p.set_edge_size(d);
    else
      return std::nullopt;
  }
  return p;
}
