#include "XYConvexGrid.h"

#include <algorithm>
#include <cmath>

#include "MBUtils.h"

bool XYConvexGrid::initialize(const XYPolygon& poly, double cell_size) {
  m_cells.clear();
  m_at.clear();
  if (!poly.is_convex() || !(cell_size > 0)) return false;
  m_poly = poly;
  m_cell_size = cell_size;
  m_x0 = poly.get_min_x();
  m_y0 = poly.get_min_y();
  // A hair under a whole number of cells stays that number (100 m / 5 m is 20 columns).
  const auto count = [&](double span) {
    return static_cast<long>(std::ceil(span / cell_size - 1e-9));
  };
  const long cols = std::max(1L, count(poly.get_max_x() - m_x0));
  const long rows = std::max(1L, count(poly.get_max_y() - m_y0));
  for (long i = 0; i < cols; ++i)
    for (long j = 0; j < rows; ++j) {
      const double x = m_x0 + i * cell_size, y = m_y0 + j * cell_size;
      XYPolygon square;
      square.add_vertex(x, y);
      square.add_vertex(x + cell_size, y);
      square.add_vertex(x + cell_size, y + cell_size);
      square.add_vertex(x, y + cell_size);
      if (!poly.intersects(square)) continue;
      m_at[{i, j}] = m_cells.size();
      Cell cell{{x, y}, {}};
      for (const GridCellVar& v : m_vars) cell.values.push_back(v.init);
      m_cells.push_back(std::move(cell));
    }
  return valid();
}

bool XYConvexGrid::addCellVar(const std::string& name, double init) {
  if (name.empty() || varIndex(name)) return false;
  m_vars.push_back({name, init, std::nullopt, std::nullopt});
  for (Cell& c : m_cells) c.values.push_back(init);
  return true;
}

bool XYConvexGrid::setCellMin(const std::string& name, double min) {
  auto ix = varIndex(name);
  if (!ix) return false;
  m_vars[*ix].min = min;
  return true;
}

bool XYConvexGrid::setCellMax(const std::string& name, double max) {
  auto ix = varIndex(name);
  if (!ix) return false;
  m_vars[*ix].max = max;
  return true;
}

std::optional<size_t> XYConvexGrid::varIndex(const std::string& name) const {
  for (size_t i = 0; i < m_vars.size(); ++i)
    if (m_vars[i].name == name) return i;
  return std::nullopt;
}

std::optional<size_t> XYConvexGrid::cellContaining(double x, double y) const {
  if (!valid()) return std::nullopt;
  const long i = static_cast<long>(std::floor((x - m_x0) / m_cell_size));
  const long j = static_cast<long>(std::floor((y - m_y0) / m_cell_size));
  auto it = m_at.find({i, j});
  if (it == m_at.end()) return std::nullopt;
  return it->second;
}

double XYConvexGrid::clamp(size_t var, double value) const {
  const GridCellVar& v = m_vars[var];
  if (v.min && value < *v.min) value = *v.min;
  if (v.max && value > *v.max) value = *v.max;
  return value;
}

bool XYConvexGrid::setValue(size_t ix, size_t var, double value) {
  if (ix >= m_cells.size() || var >= m_vars.size()) return false;
  m_cells[ix].values[var] = clamp(var, value);
  return true;
}

bool XYConvexGrid::addValue(size_t ix, size_t var, double delta) {
  if (ix >= m_cells.size() || var >= m_vars.size()) return false;
  return setValue(ix, var, m_cells[ix].values[var] + delta);
}

void XYConvexGrid::resetAll() {
  for (size_t v = 0; v < m_vars.size(); ++v) resetVar(v);
}

void XYConvexGrid::resetVar(size_t var) {
  if (var >= m_vars.size()) return;
  for (Cell& c : m_cells) c.values[var] = m_vars[var].init;
}

std::string XYConvexGrid::cellText(size_t ix, bool changed_only) const {
  std::string out;
  for (size_t v = 0; v < m_vars.size(); ++v) {
    const double value = m_cells[ix].values[v];
    if (changed_only && value == m_vars[v].init) continue;
    out += ":" + m_vars[v].name + ":" + doubleToStringX(value, 6);
  }
  return out.empty() ? "" : "cell=" + std::to_string(ix) + out;
}

std::string XYConvexGrid::get_spec() const {
  std::string s = m_poly.get_spec_pts(6) + ",cell_size=" + doubleToStringX(m_cell_size, 6);
  std::string vars, mins, maxs;
  for (const GridCellVar& v : m_vars) {
    vars += (vars.empty() ? "" : ":") + v.name + ":" + doubleToStringX(v.init, 6);
    if (v.min) mins += ",cell_min=" + v.name + ":" + doubleToStringX(*v.min, 6);
    if (v.max) maxs += ",cell_max=" + v.name + ":" + doubleToStringX(*v.max, 6);
  }
  if (!vars.empty()) s += ",cell_vars=" + vars;
  s += mins + maxs;
  for (size_t ix = 0; ix < m_cells.size(); ++ix)
    if (std::string cell = cellText(ix, true); !cell.empty()) s += "," + cell;
  if (!m_label.empty()) s += ",label=" + m_label;
  return s;
}

std::string XYConvexGrid::get_spec_cells(const std::vector<size_t>& cells) const {
  std::string s = "label=" + m_label;
  for (size_t ix : cells)
    if (ix < m_cells.size()) s += "," + cellText(ix, false);
  return s;
}
