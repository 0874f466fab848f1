// A grid of square cells over a convex polygon (users guide 60.2): the polygon's bounding
// box is covered with squares of cell_size from its lower-left corner, and the squares
// that do not touch the polygon are dropped. Cells are numbered column by column (x, then
// y, from the lower left), which gives the guide's VIEW_GRID example its 2x2 block of
// cells 211, 212, 237 and 238. Each cell holds one value per cell variable, each variable
// with an initial value and an optional minimum and maximum that clamp every change.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "XYPolygon.h"

struct GridCellVar {
  std::string name;
  double init = 0;
  std::optional<double> min;
  std::optional<double> max;
};

class XYConvexGrid {
 public:
  // False (and the grid left empty) unless the polygon is convex and cell_size > 0.
  bool initialize(const XYPolygon& poly, double cell_size);
  // False for a name already declared. Values of existing cells start at `init`.
  bool addCellVar(const std::string& name, double init);
  bool setCellMin(const std::string& name, double min);
  bool setCellMax(const std::string& name, double max);

  bool valid() const { return !m_cells.empty(); }
  size_t size() const { return m_cells.size(); }
  double cellSize() const { return m_cell_size; }
  const XYPolygon& polygon() const { return m_poly; }
  const std::vector<GridCellVar>& cellVars() const { return m_vars; }
  std::optional<size_t> varIndex(const std::string& name) const;
  // Lower-left corner of cell `ix`.
  std::pair<double, double> cellCorner(size_t ix) const { return m_cells.at(ix).corner; }
  // The cell whose square holds the point (a point on a shared edge goes to the cell
  // above / to the right); nothing outside the grid.
  std::optional<size_t> cellContaining(double x, double y) const;

  double value(size_t ix, size_t var) const { return m_cells.at(ix).values.at(var); }
  // Set or add to a value, clamped to the variable's range; false for a bad index.
  bool setValue(size_t ix, size_t var, double value);
  bool addValue(size_t ix, size_t var, double delta);
  void resetAll();
  void resetVar(size_t var);

  void set_label(const std::string& label) { m_label = label; }
  const std::string& get_label() const { return m_label; }

  // "pts={..},cell_size=5,cell_vars=x:0:y:0,cell_min=x:0,cell_max=x:50,
  //  cell=211:x:50,...,label=psg": only cells with a value other than its initial one,
  // each with only those values.
  std::string get_spec() const;
  // "label=psg,cell=211:x:50,...": the given cells with every value (VIEW_GRID_DELTA).
  std::string get_spec_cells(const std::vector<size_t>& cells) const;

 private:
  struct Cell {
    std::pair<double, double> corner;
    std::vector<double> values;
  };
  double clamp(size_t var, double value) const;
  std::string cellText(size_t ix, bool changed_only) const;

  XYPolygon m_poly;
  double m_cell_size = 0;
  double m_x0 = 0, m_y0 = 0;  // the bounding box's lower-left corner
  std::vector<Cell> m_cells;
  std::map<std::pair<long, long>, size_t> m_at;  // (column, row) -> cell index
  std::vector<GridCellVar> m_vars;
  std::string m_label;
};
