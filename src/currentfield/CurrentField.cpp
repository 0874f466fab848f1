#include "CurrentField.h"

#include <cmath>

#include "GeomUtils.h"
#include "MBUtils.h"
#include "XYFormatUtils.h"

namespace {
// "x, y, heading, magnitude" or an XYVector spec ("x=..,y=..,ang=..,mag=..").
std::optional<XYVector> parseSample(const std::string& line) {
  if (line.find('=') != std::string::npos) {
    XYVector v = string_to_vector(line);
    if (!v.valid()) return std::nullopt;
    return v;
  }
  const std::vector<std::string> parts = parseString(line, ',');
  if (parts.size() != 4) return std::nullopt;
  double vals[4] = {0, 0, 0, 0};
  for (size_t i = 0; i < 4; ++i)
    if (!setDoubleOnString(vals[i], stripBlankEnds(parts[i]))) return std::nullopt;
  return XYVector(vals[0], vals[1], vals[2], vals[3]);
}
}  // namespace

CurrentField CurrentField::fromText(const std::string& text, std::vector<std::string>& problems) {
  CurrentField field;
  int line_no = 0;
  for (const std::string& raw : parseString(text, '\n')) {
    ++line_no;
    std::string line = raw;
    const size_t comment = line.find("//");
    if (comment != std::string::npos) line.erase(comment);
    line = stripBlankEnds(line);
    if (line.empty()) continue;
    const std::string where = "line " + std::to_string(line_no) + ": ";
    if (strBegins(tolower(line), "radius")) {
      std::string value = line;
      biteStringX(value, '=');
      double radius = 0;
      if (setDoubleOnString(radius, value) && radius > 0)
        field.setRadius(radius);
      else
        problems.push_back(where + "expected radius = <positive number>, got: " + line);
      continue;
    }
    if (auto sample = parseSample(line))
      field.addSample(*sample);
    else
      problems.push_back(where +
                         "expected x, y, heading, magnitude or x=,y=,ang=,mag=, got: " + line);
  }
  return field;
}

std::optional<XYVector> CurrentField::driftAt(double x, double y) const {
  double wsum = 0;
  double xdot = 0;
  double ydot = 0;
  for (const XYVector& s : m_samples) {
    const double d = distPointToPoint(x, y, s.x(), s.y());
    if (m_radius > 0 && d > m_radius) continue;
    if (d < 1e-9) return XYVector(x, y, s.ang(), s.mag());
    const double w = 1.0 / d;
    wsum += w;
    xdot += w * s.xdot();
    ydot += w * s.ydot();
  }
  if (wsum <= 0) return std::nullopt;
  XYVector drift;
  drift.set_position(x, y);
  drift.set_vector_xy(xdot / wsum, ydot / wsum);
  return drift;
}

std::string CurrentField::summary() const {
  return "samples=" + std::to_string(m_samples.size()) +
         ",radius=" + (m_radius > 0 ? doubleToStringX(m_radius, 2) : std::string("unlimited"));
}
