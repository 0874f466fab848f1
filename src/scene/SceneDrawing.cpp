#include "SceneDrawing.h"

#include <algorithm>
#include <cmath>

#include "MBUtils.h"
#include "VehicleShapes.h"

namespace {

const SceneColor kWhite{1, 1, 1};

struct Hints {
  SceneColor edge, vertex, label, fill;
  double edge_width = 1, vertex_size = 2, fill_opacity = 0.3;
};

// The object's hint, else the kind's setting, else the default.
Hints resolve(const XYObject& o, const GeoStyle& g, const Hints& defaults) {
  Hints h = defaults;
  h.edge = colorOr(o.get_edge_color(), colorOr(g.edge_color, defaults.edge));
  h.vertex = colorOr(o.get_vertex_color(), colorOr(g.vertex_color, defaults.vertex));
  h.label = colorOr(o.get_label_color(), colorOr(g.label_color, defaults.label));
  h.fill = colorOr(o.get_fill_color(), colorOr(g.fill_color, defaults.fill));
  if (o.get_edge_size() >= 0)
    h.edge_width = o.get_edge_size();
  else if (g.edge_width >= 0)
    h.edge_width = g.edge_width;
  if (o.get_vertex_size() >= 0)
    h.vertex_size = o.get_vertex_size();
  else if (g.vertex_size >= 0)
    h.vertex_size = g.vertex_size;
  if (o.get_fill_transparency() >= 0) h.fill_opacity = o.get_fill_transparency();
  return h;
}

Hints defaultsFor(ShapeKind kind) {
  const SceneColor none{0, 0, 0, true};
  switch (kind) {
    case ShapeKind::Point:
      return {none, {1, 0, 0}, kWhite, none, 1, 3, 0.3};
    case ShapeKind::Polygon:
      return {{1, 1, 0}, {1, 0, 0}, kWhite, none, 1, 2, 0.3};
    case ShapeKind::SegList:
      return {kWhite, {0.118, 0.565, 1}, kWhite, none, 1, 2, 0.3};
    case ShapeKind::Seglr:
      return {kWhite, {0.196, 0.804, 0.196}, kWhite, none, 1, 2, 0.3};
    case ShapeKind::Circle:
      return {{1, 1, 0}, none, kWhite, none, 1, 0, 0.3};
    case ShapeKind::Vector:
      return {{1, 1, 0}, none, kWhite, none, 1, 0, 0.3};
    case ShapeKind::Marker:
      return {{0, 0, 0}, none, kWhite, {1, 0.647, 0}, 1, 0, 1};
    default:
      return {kWhite, none, kWhite, kWhite, 1, 0, 0.35};
  }
}

void addVertices(DrawItem& item, const std::vector<double>& xy, const Hints& h) {
  if (h.vertex.invisible || h.vertex_size <= 0 || xy.empty()) return;
  Primitive p;
  p.kind = Primitive::Kind::Points;
  p.xy = xy;
  p.edge = h.vertex;
  p.width = h.vertex_size;
  item.prims.push_back(std::move(p));
}

void addLabel(DrawItem& item, const XYObject& o, const GeoStyle& g, const Hints& h, double x,
              double y) {
  const std::string& text = o.get_msg().empty() ? o.get_label() : o.get_msg();
  if (!g.labels || text.empty() || h.label.invisible) return;
  Primitive p;
  p.kind = Primitive::Kind::Text;
  p.xy = {x, y};
  p.edge = h.label;
  p.text = text;
  p.dx = 6;
  p.dy = 4;
  item.prims.push_back(std::move(p));
}

std::vector<double> vertices(const XYSegList& s) {
  std::vector<double> xy;
  xy.reserve(s.size() * 2);
  for (unsigned i = 0; i < s.size(); ++i) {
    xy.push_back(s.get_vx(i));
    xy.push_back(s.get_vy(i));
  }
  return xy;
}

Primitive outline(Primitive::Kind kind, std::vector<double> xy, const Hints& h, bool filled) {
  Primitive p;
  p.kind = kind;
  p.xy = std::move(xy);
  p.edge = h.edge_width > 0 ? h.edge : SceneColor{0, 0, 0, true};
  p.width = h.edge_width;
  if (filled) {
    p.fill = h.fill;
    p.fill_opacity = h.fill_opacity;
  }
  return p;
}

// An arrow head at (x,y) pointing along `deg` (compass), `size` metres long.
Primitive arrowHead(double x, double y, double deg, double size, const Hints& h) {
  const double a = deg * M_PI / 180;
  const double bx = x - size * std::sin(a), by = y - size * std::cos(a);
  const double px = size * 0.5 * std::cos(a), py = -size * 0.5 * std::sin(a);
  Primitive p = outline(Primitive::Kind::Poly, {x, y, bx + px, by + py, bx - px, by - py}, h, true);
  p.fill = h.edge;
  p.fill_opacity = 1;
  return p;
}

SceneColor gridColor(double frac) {
  frac = std::clamp(frac, 0.0, 1.0);
  return {frac, 0.2, 1 - frac};
}

}  // namespace

bool isTimeDependent(const GeoShapes::Entry& entry) {
  const ShapeKind k = kindOf(entry.shape);
  return k == ShapeKind::RangePulse || k == ShapeKind::CommsPulse;
}

std::optional<DrawItem> drawShape(const std::string& id, const GeoShapes::Entry& entry,
                                  const SceneSettings& settings, double now) {
  const ShapeKind kind = kindOf(entry.shape);
  const GeoStyle& g = settings.geo[static_cast<int>(kind)];
  if (!g.viewable) return std::nullopt;
  DrawItem item;
  item.id = id;
  const Hints d = defaultsFor(kind);
  switch (kind) {
    case ShapeKind::Point: {
      const auto& p = std::get<XYPoint>(entry.shape);
      item.layer = kLayerPoint;
      const Hints h = resolve(p, g, d);
      addVertices(item, {p.x(), p.y()}, h);
      addLabel(item, p, g, h, p.x(), p.y());
      break;
    }
    case ShapeKind::Polygon: {
      const auto& p = std::get<XYPolygon>(entry.shape);
      item.layer = kLayerPolygon;
      const Hints h = resolve(p, g, d);
      std::vector<double> xy = vertices(p);
      if (p.size() >= 3) item.prims.push_back(outline(Primitive::Kind::Poly, xy, h, true));
      addVertices(item, xy, h);
      if (p.size() > 0) {
        const double cx = p.size() >= 3 ? p.get_centroid_x() : p.get_vx(0);
        const double cy = p.size() >= 3 ? p.get_centroid_y() : p.get_vy(0);
        addLabel(item, p, g, h, cx, cy);
      }
      break;
    }
    case ShapeKind::SegList: {
      const auto& s = std::get<XYSegList>(entry.shape);
      item.layer = kLayerSegList;
      const Hints h = resolve(s, g, d);
      std::vector<double> xy = vertices(s);
      if (s.size() >= 2) item.prims.push_back(outline(Primitive::Kind::Line, xy, h, false));
      addVertices(item, xy, h);
      addLabel(item, s, g, h, s.get_vx(0), s.get_vy(0));
      break;
    }
    case ShapeKind::Seglr: {
      const auto& s = std::get<XYSeglr>(entry.shape);
      item.layer = kLayerVector;
      const Hints h = resolve(s, g, d);
      std::vector<double> xy = vertices(s.get_seglist());
      Primitive line = outline(Primitive::Kind::Line, xy, h, false);
      line.xy.push_back(s.get_ray_base_x());
      line.xy.push_back(s.get_ray_base_y());
      item.prims.push_back(line);
      item.prims.push_back(arrowHead(s.get_ray_base_x(), s.get_ray_base_y(), s.get_ray_angle(),
                                     std::max(1.0, s.get_head_size()), h));
      addVertices(item, xy, h);
      addLabel(item, s, g, h, s.get_ray_base_x(), s.get_ray_base_y());
      break;
    }
    case ShapeKind::Circle: {
      const auto& c = std::get<XYCircle>(entry.shape);
      item.layer = kLayerCircle;
      const Hints h = resolve(c, g, d);
      Primitive p = outline(Primitive::Kind::Circle, {c.get_x(), c.get_y()}, h, true);
      p.radius = c.get_radius();
      item.prims.push_back(p);
      addVertices(item, {c.get_x(), c.get_y()}, h);
      addLabel(item, c, g, h, c.get_x(), c.get_y() + c.get_radius());
      break;
    }
    case ShapeKind::Vector: {
      const auto& v = std::get<XYVector>(entry.shape);
      item.layer = kLayerVector;
      const Hints h = resolve(v, g, d);
      const double a = v.ang() * M_PI / 180;
      const double tx = v.x() + v.mag() * std::sin(a), ty = v.y() + v.mag() * std::cos(a);
      item.prims.push_back(outline(Primitive::Kind::Line, {v.x(), v.y(), tx, ty}, h, false));
      const double head = v.get_head_size() > 0 ? v.get_head_size() : std::max(1.0, v.mag() / 5);
      item.prims.push_back(arrowHead(tx, ty, v.ang(), head, h));
      addVertices(item, {v.x(), v.y()}, h);
      addLabel(item, v, g, h, tx, ty);
      break;
    }
    case ShapeKind::Marker: {
      const auto& m = std::get<XYMarker>(entry.shape);
      item.layer = kLayerMarker;
      Hints h = resolve(m, g, d);
      h.fill = colorOr(m.get_color(), h.fill);
      h.edge_width = settings.marker_edge_width;
      const double half = m.get_width() * m.get_scale() * settings.marker_scale / 2;
      const double x = m.get_vx(), y = m.get_vy();
      const std::string t = tolower(m.get_type());
      if (t == "circle" || t == "efield" || t == "gateway") {
        Primitive p = outline(Primitive::Kind::Circle, {x, y}, h, true);
        p.radius = half;
        p.fill_opacity = 1;
        item.prims.push_back(p);
      } else if (t == "triangle") {
        Primitive p = outline(Primitive::Kind::Poly,
                              {x, y + half, x + half, y - half, x - half, y - half}, h, true);
        p.fill_opacity = 1;
        item.prims.push_back(p);
      } else if (t == "diamond") {
        Primitive p = outline(Primitive::Kind::Poly,
                              {x, y + half, x + half, y, x, y - half, x - half, y}, h, true);
        p.fill_opacity = 1;
        item.prims.push_back(p);
      } else {  // square and any other type
        Primitive p = outline(
            Primitive::Kind::Poly,
            {x - half, y - half, x + half, y - half, x + half, y + half, x - half, y + half}, h,
            true);
        p.fill_opacity = 1;
        item.prims.push_back(p);
      }
      addLabel(item, m, g, h, x + half, y);
      break;
    }
    case ShapeKind::RangePulse: {
      const auto& rp = std::get<XYRangePulse>(entry.shape);
      item.layer = kLayerPulse;
      auto frame = rp.frameAt(now - entry.received);
      if (!frame) return std::nullopt;
      Hints h = resolve(rp, g, d);
      Primitive p = outline(Primitive::Kind::Circle, {rp.x, rp.y}, h, true);
      p.radius = frame->radius;
      p.fill_opacity = rp.fill * frame->opacity;
      p.edge_opacity = frame->opacity;
      item.prims.push_back(p);
      break;
    }
    case ShapeKind::CommsPulse: {
      const auto& cp = std::get<XYCommsPulse>(entry.shape);
      item.layer = kLayerPulse;
      const double elapsed = now - entry.received;
      if (cp.get_duration() <= 0 || elapsed > cp.get_duration()) return std::nullopt;
      const double fade = 1 - std::max(0.0, elapsed) / cp.get_duration();
      Hints h = d;
      h.fill = colorOr(cp.get_fill_color(), colorOr(g.fill_color, d.fill));
      h.edge = colorOr(cp.get_edge_color(), colorOr(g.edge_color, d.edge));
      h.edge_width = cp.get_edge_size() >= 0 ? cp.get_edge_size() : 0;
      // A wedge: a point at the sender, `beam_width` metres wide at the receiver.
      const double dx = cp.get_tx() - cp.get_sx(), dy = cp.get_ty() - cp.get_sy();
      const double len = std::hypot(dx, dy);
      if (len <= 0) return std::nullopt;
      const double nx = -dy / len * cp.get_beam_width() / 2,
                   ny = dx / len * cp.get_beam_width() / 2;
      Primitive p = outline(Primitive::Kind::Poly,
                            {cp.get_sx(), cp.get_sy(), cp.get_tx() + nx, cp.get_ty() + ny,
                             cp.get_tx() - nx, cp.get_ty() - ny},
                            h, true);
      p.fill_opacity = cp.get_fill() * fade;
      p.edge_opacity = fade;
      item.prims.push_back(p);
      break;
    }
    case ShapeKind::Grid: {
      const auto& grid = std::get<XYConvexGrid>(entry.shape);
      item.layer = kLayerGrid;
      const double cs = grid.cellSize();
      // Cells shaded by their first variable between its min and max (or 0..max seen).
      double lo = 0, hi = 0;
      const bool has_var = !grid.cellVars().empty();
      if (has_var) {
        const GridCellVar& var = grid.cellVars()[0];
        lo = var.min.value_or(var.init);
        hi = var.max.value_or(lo);
        if (!var.max)
          for (size_t i = 0; i < grid.size(); ++i) hi = std::max(hi, grid.value(i, 0));
      }
      for (size_t i = 0; i < grid.size(); ++i) {
        auto [x, y] = grid.cellCorner(i);
        const double v = has_var ? grid.value(i, 0) : lo;
        Hints h = d;
        h.edge = SceneColor{0.5, 0.5, 0.5};
        h.fill = gridColor(hi > lo ? (v - lo) / (hi - lo) : 0);
        h.fill_opacity = settings.grid_opaqueness;
        h.edge_width = 1;
        item.prims.push_back(
            outline(Primitive::Kind::Poly, {x, y, x + cs, y, x + cs, y + cs, x, y + cs}, h, true));
      }
      break;
    }
  }
  if (item.prims.empty()) return std::nullopt;
  return item;
}

std::string vehicleLabel(const Scene& scene, const Scene::Vehicle& v, double now) {
  const SceneSettings& s = scene.settings();
  const std::string& mode = s.vehicles_name_mode;
  if (mode == "off") return "";
  std::string label = v.record.name;
  if (mode == "names+mode" || mode == "names+shortmode") {
    std::string m = v.record.mode;
    if (mode == "names+shortmode" && m.find(':') != std::string::npos)
      m = m.substr(m.rfind(':') + 1);
    if (strBegins(m, "MODE@")) m = m.substr(5);
    if (!m.empty()) label += " (" + m + ")";
    const std::string& stop = v.record.allstop;
    if (!stop.empty() && !MOOSStrCmp(stop, "clear") && !MOOSStrCmp(stop, "unknown"))
      label += " (" + stop + ")";
  } else if (mode == "names+depth") {
    label += " (depth=" + doubleToStringX(v.record.depth.value_or(0), 1) + ")";
  }
  if (scene.isStale(v, now))
    label += " (Stale Report: " + std::to_string(static_cast<long>(now - v.received)) + ")";
  return label;
}

std::optional<DrawItem> drawVehicle(const Scene& scene, const Scene::Vehicle& v, double now) {
  const SceneSettings& s = scene.settings();
  if (!s.vehicles_viewable) return std::nullopt;
  DrawItem item;
  item.id = "vehicle:" + v.record.name;
  item.layer = kLayerVehicle;
  const bool active = scene.activeVehicle() == v.record.name;
  Primitive body;
  body.kind = Primitive::Kind::Body;
  body.xy = {v.x, v.y};
  body.shape = vehicleShapeName(v.record.type);
  body.heading = v.record.heading.value_or(0);
  body.length = v.record.length.value_or(4) * s.vehicles_shape_scale;
  body.min_pixels = 14 * s.vehicles_shape_scale;
  body.edge = SceneColor{0, 0, 0};
  body.fill = active ? colorOr(s.vehicles_active_color, {1, 0, 0})
                     : colorOr(v.record.color, colorOr(s.vehicles_inactive_color, {1, 1, 0}));
  body.fill_opacity = 1;
  item.prims.push_back(body);
  const std::string label = vehicleLabel(scene, v, now);
  const SceneColor name_color = colorOr(s.vehicles_name_color, kWhite);
  if (!label.empty() && !name_color.invisible) {
    Primitive t;
    t.kind = Primitive::Kind::Text;
    t.xy = {v.x, v.y};
    t.text = label;
    t.edge = name_color;
    t.dx = 12;
    t.dy = -12;
    item.prims.push_back(t);
  }
  return item;
}

std::optional<DrawItem> drawTrail(const Scene& scene, const Scene::Vehicle& v) {
  const SceneSettings& s = scene.settings();
  if (!s.trails_viewable || !s.vehicles_viewable) return std::nullopt;
  DrawItem item;
  item.id = "trail:" + v.record.name;
  item.layer = kLayerTrail;
  item.max_points = s.trails_length;
  Primitive p;
  p.kind = s.trails_connect_viewable ? Primitive::Kind::Line : Primitive::Kind::Points;
  p.edge = colorOr(s.trails_color, kWhite);
  p.width = s.trails_point_size;
  for (const auto& [x, y] : v.trail) {
    p.xy.push_back(x);
    p.xy.push_back(y);
  }
  item.prims.push_back(std::move(p));
  return item;
}

std::vector<DrawItem> drawScene(const Scene& scene, double now) {
  std::vector<DrawItem> items;
  for (const auto& [id, e] : scene.shapes().entries())
    if (auto item = drawShape(id, e, scene.settings(), now)) items.push_back(std::move(*item));
  for (const auto& [name, v] : scene.vehicles()) {
    if (auto t = drawTrail(scene, v)) items.push_back(std::move(*t));
    if (auto b = drawVehicle(scene, v, now)) items.push_back(std::move(*b));
  }
  std::stable_sort(items.begin(), items.end(),
                   [](const DrawItem& a, const DrawItem& b) { return a.layer < b.layer; });
  return items;
}
