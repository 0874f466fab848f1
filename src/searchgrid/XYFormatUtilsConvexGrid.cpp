#include "XYFormatUtilsConvexGrid.h"

#include "MBUtils.h"
#include "SpecPairs.h"
#include "XYFormatUtils.h"

namespace {

// "x:0:y:100" -> {{x,0},{y,100}}; false on an odd count or a non-number.
bool namedValues(const std::string& text, std::vector<std::pair<std::string, double>>& out) {
  const std::vector<std::string> parts = parseString(text, ':');
  if (parts.size() % 2 != 0) return false;
  for (size_t i = 0; i < parts.size(); i += 2) {
    double v = 0;
    const std::string name = stripBlankEnds(parts[i]);
    if (name.empty() || !setDoubleOnString(v, stripBlankEnds(parts[i + 1]))) return false;
    out.emplace_back(name, v);
  }
  return true;
}

XYConvexGrid failed(std::string* error, const std::string& why) {
  if (error) *error = why;
  return XYConvexGrid();
}

}  // namespace

XYConvexGrid string2ConvexGrid(const std::string& spec, std::string* error) {
  std::string pts, label;
  double cell_size = 0;
  std::vector<std::pair<std::string, double>> vars, mins, maxs;
  std::vector<std::string> cells;
  for (const SpecPair& p : splitSpecPairs(spec)) {
    const std::string value = stripBlankEnds(p.value);
    if (p.param == "pts") {
      pts = value.rfind('{', 0) == 0 ? "pts=" + value : "pts={" + value + "}";
    } else if (p.param == "cell_size") {
      if (!setPosDoubleOnString(cell_size, value))
        return failed(error, "cell_size must be a number > 0: " + value);
    } else if (p.param == "cell_vars" || p.param == "cell_min" || p.param == "cell_max") {
      auto& list = p.param == "cell_vars" ? vars : p.param == "cell_min" ? mins : maxs;
      if (!namedValues(value, list))
        return failed(error, "expected " + p.param + "=var:value[:var:value...]: " + value);
    } else if (p.param == "cell") {
      cells.push_back(value);
    } else if (p.param == "label") {
      label = value;
    } else {
      return failed(error, "unknown grid component '" + p.param + "'");
    }
  }
  if (pts.empty()) return failed(error, "no pts={...} polygon");
  if (cell_size <= 0) return failed(error, "no cell_size");
  XYConvexGrid grid;
  if (!grid.initialize(string_to_poly(pts), cell_size))
    return failed(error, "pts must be a convex polygon: " + pts);
  for (const auto& [name, init] : vars)
    if (!grid.addCellVar(name, init)) return failed(error, "cell variable " + name + " twice");
  for (const auto& [name, v] : mins)
    if (!grid.setCellMin(name, v)) return failed(error, "cell_min of unknown variable " + name);
  for (const auto& [name, v] : maxs)
    if (!grid.setCellMax(name, v)) return failed(error, "cell_max of unknown variable " + name);
  for (const std::string& cell : cells) {
    std::string rest = cell;
    unsigned int ix = 0;
    std::vector<std::pair<std::string, double>> values;
    if (!setUIntOnString(ix, stripBlankEnds(biteString(rest, ':'))) || ix >= grid.size() ||
        !namedValues(rest, values))
      return failed(error, "bad cell=" + cell);
    for (const auto& [name, v] : values) {
      auto var = grid.varIndex(name);
      if (!var) return failed(error, "cell=" + cell + " names an unknown variable");
      grid.setValue(ix, *var, v);
    }
  }
  grid.set_label(label);
  if (error) error->clear();
  return grid;
}
