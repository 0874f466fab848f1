#include "ScenePageJson.h"

#include "DrawList.h"
#include "GeoShapes.h"
#include "MBUtils.h"
#include "VehicleShapes.h"

std::string vehicleOutlinesJson() {
  std::string out = "{";
  for (const std::string& shape : vehicleShapeNames()) {
    if (out.size() > 1) out += ",";
    appendJsonString(out, shape);
    out += ":[";
    const Outline& o = vehicleOutline(shape);
    for (size_t i = 0; i < o.size(); ++i) {
      if (i) out += ",";
      appendJsonNumber(out, o[i].first);
      out += ",";
      appendJsonNumber(out, o[i].second);
    }
    out += "]";
  }
  return out + "}";
}

std::string pageSettingsJson(const SceneSettings& s,
                             const std::vector<std::pair<std::string, std::string>>& more) {
  std::string out = "{";
  auto key = [&out](const std::string& name) {
    if (out.size() > 1) out += ",";
    appendJsonString(out, name);
    out += ":";
  };
  auto flag = [&](const std::string& name, bool v) { key(name), out += v ? "true" : "false"; };
  auto num = [&](const std::string& name, double v) { key(name), appendJsonNumber(out, v); };
  auto text = [&](const std::string& name, const std::string& v) {
    key(name), appendJsonString(out, v);
  };
  flag("hash_viewable", s.hash_viewable);
  num("hash_delta", s.hash_delta);
  num("hash_shade", s.hash_shade);
  num("back_shade", s.back_shade);
  flag("tiff_viewable", s.tiff_viewable);
  flag("datum_viewable", s.datum_viewable);
  num("datum_size", s.datum_size);
  flag("full_screen", s.full_screen);
  flag("vehicles_viewable", s.vehicles_viewable);
  flag("trails_viewable", s.trails_viewable);
  flag("trails_connect_viewable", s.trails_connect_viewable);
  text("vehicles_name_mode", s.vehicles_name_mode);
  text("center_view", s.center_view);
  for (int k = 0; k <= static_cast<int>(ShapeKind::Grid); ++k) {
    const std::string kind = kindName(static_cast<ShapeKind>(k));
    flag(kind + "_viewable_all", s.geo[k].viewable);
    flag(kind + "_viewable_labels", s.geo[k].labels);
  }
  text("datum_color_hex", colorOr(s.datum_color, {1, 0, 0}).hex());
  for (const auto& [name, value] : more) text(name, value);
  return out + "}";
}

std::string activeVehicleJson(const Scene& scene, double now) {
  const Scene::Vehicle* v = scene.vehicle(scene.activeVehicle());
  if (!v) return "null";
  const NodeRecord& r = v->record;
  std::string out = "{\"name\":";
  auto num = [&out](const char* name, double value) {
    out += std::string(",\"") + name + "\":";
    appendJsonNumber(out, value);
  };
  appendJsonString(out, r.name);
  out += ",\"type\":";
  appendJsonString(out, r.type);
  num("x", v->x);
  num("y", v->y);
  // Degrees want more digits than appendJsonNumber's centimetres.
  if (r.lat) out += ",\"lat\":" + doubleToStringX(*r.lat, 8);
  if (r.lon) out += ",\"lon\":" + doubleToStringX(*r.lon, 8);
  num("spd", r.speed.value_or(0));
  num("hdg", r.heading.value_or(0));
  num("dep", r.depth.value_or(0));
  num("age", now - v->received);
  return out + "}";
}

std::string vehiclePositionsJson(const Scene& scene) {
  std::string out = "{";
  for (const auto& [name, v] : scene.vehicles()) {
    if (out.size() > 1) out += ",";
    appendJsonString(out, name);
    out += ":{\"x\":";
    appendJsonNumber(out, v.x);
    out += ",\"y\":";
    appendJsonNumber(out, v.y);
    out += "}";
  }
  return out + "}";
}
