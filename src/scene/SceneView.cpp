#include "SceneView.h"

#include <algorithm>

namespace {

void grow(std::optional<SceneBounds>& b, double x, double y) {
  if (!b) b = SceneBounds{x, x, y, y};
  b->x_min = std::min(b->x_min, x);
  b->x_max = std::max(b->x_max, x);
  b->y_min = std::min(b->y_min, y);
  b->y_max = std::max(b->y_max, y);
}

}  // namespace

std::optional<SceneBounds> sceneBounds(const Scene& scene) {
  std::optional<SceneBounds> b;
  for (const auto& [name, v] : scene.vehicles()) {
    grow(b, v.x, v.y);
    for (const auto& [x, y] : v.trail) grow(b, x, y);
  }
  for (const auto& [id, e] : scene.shapes().entries()) {
    std::visit(
        [&b](const auto& s) {
          using T = std::decay_t<decltype(s)>;
          if constexpr (std::is_same_v<T, XYPoint>) {
            grow(b, s.x(), s.y());
          } else if constexpr (std::is_same_v<T, XYPolygon> || std::is_same_v<T, XYSegList>) {
            for (unsigned i = 0; i < s.size(); ++i) grow(b, s.get_vx(i), s.get_vy(i));
          } else if constexpr (std::is_same_v<T, XYCircle>) {
            grow(b, s.get_x() - s.get_radius(), s.get_y() - s.get_radius());
            grow(b, s.get_x() + s.get_radius(), s.get_y() + s.get_radius());
          } else if constexpr (std::is_same_v<T, XYMarker> || std::is_same_v<T, XYVector>) {
            if constexpr (std::is_same_v<T, XYMarker>)
              grow(b, s.get_vx(), s.get_vy());
            else
              grow(b, s.x(), s.y());
          } else if constexpr (std::is_same_v<T, XYConvexGrid>) {
            const XYPolygon& p = s.polygon();
            for (unsigned i = 0; i < p.size(); ++i) grow(b, p.get_vx(i), p.get_vy(i));
          }
        },
        e.shape);
  }
  return b;
}

SceneView fitView(const std::optional<SceneBounds>& b, int width, int height) {
  const SceneBounds r = b.value_or(SceneBounds{-100, 100, -100, 100});
  SceneView v;
  v.cx = (r.x_min + r.x_max) / 2;
  v.cy = (r.y_min + r.y_max) / 2;
  // 10% margin each side, at least 50 m across.
  const double w = std::max(50.0, (r.x_max - r.x_min) * 1.2);
  const double h = std::max(50.0, (r.y_max - r.y_min) * 1.2);
  v.mpp = std::max(w / std::max(1, width), h / std::max(1, height));
  return v;
}
