#include "VehicleShapes.h"

#include <cmath>
#include <map>

#include "MBUtils.h"

namespace {

Outline mirrored(const Outline& right_side) {
  // Right side from bow to stern; the left side is its mirror, stern to bow.
  Outline o = right_side;
  for (auto it = right_side.rbegin(); it != right_side.rend(); ++it)
    if (it->first != 0) o.emplace_back(-it->first, it->second);
  return o;
}

Outline circle(int n, double r) {
  Outline o;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    o.emplace_back(r * std::sin(a), r * std::cos(a));
  }
  return o;
}

const std::map<std::string, Outline>& outlines() {
  static const std::map<std::string, Outline> table = {
      {"kayak",
       mirrored({{0, 0.5}, {0.06, 0.38}, {0.1, 0.15}, {0.11, -0.1}, {0.08, -0.4}, {0, -0.5}})},
      {"uuv", mirrored({{0, 0.5},
                        {0.05, 0.45},
                        {0.07, 0.35},
                        {0.07, -0.4},
                        {0.04, -0.48},
                        {0.1, -0.5},
                        {0, -0.46}})},
      {"glider", mirrored({{0, 0.5},
                           {0.05, 0.42},
                           {0.05, 0.05},
                           {0.4, -0.05},
                           {0.4, -0.1},
                           {0.05, -0.1},
                           {0.05, -0.45},
                           {0, -0.5}})},
      {"mokai",
       mirrored({{0, 0.5}, {0.1, 0.35}, {0.15, 0.1}, {0.15, -0.4}, {0.12, -0.5}, {0, -0.5}})},
      {"ship", mirrored({{0, 0.5}, {0.12, 0.3}, {0.15, 0.1}, {0.15, -0.5}, {0, -0.5}})},
      {"longship", mirrored({{0, 0.5}, {0.07, 0.35}, {0.08, 0.2}, {0.08, -0.5}, {0, -0.5}})},
      {"heron", mirrored({{0, 0.3},
                          {0.25, 0.3},
                          {0.3, 0.5},
                          {0.35, 0.3},
                          {0.35, -0.5},
                          {0.25, -0.5},
                          {0.25, -0.2},
                          {0, -0.2}})},
      {"wamv", mirrored({{0, 0.25},
                         {0.3, 0.25},
                         {0.35, 0.5},
                         {0.4, 0.25},
                         {0.4, -0.5},
                         {0.3, -0.5},
                         {0.3, -0.25},
                         {0, -0.25}})},
      {"buoy", circle(16, 0.5)},
      {"swimmer", {{0, 0.5}, {0.3, -0.4}, {-0.3, -0.4}}},
      {"cray", mirrored({{0, 0.5}, {0.2, 0.3}, {0.25, -0.3}, {0.15, -0.5}, {0, -0.45}})},
  };
  return table;
}

}  // namespace

std::string vehicleShapeName(const std::string& type) {
  const std::string t = tolower(stripBlankEnds(type));
  if (t == "auv") return "uuv";
  if (t == "crayx" || t == "bcray" || t == "bcrayx") return "cray";
  if (outlines().count(t)) return t;
  return "ship";
}

const Outline& vehicleOutline(const std::string& shape_name) {
  auto it = outlines().find(shape_name);
  return it == outlines().end() ? outlines().at("ship") : it->second;
}

const std::vector<std::string>& vehicleShapeNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& [name, o] : outlines()) n.push_back(name);
    return n;
  }();
  return names;
}
