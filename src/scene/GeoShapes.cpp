#include "GeoShapes.h"

#include <vector>

#include "MBUtils.h"
#include "SpecPairs.h"
#include "XYFormatUtils.h"
#include "XYFormatUtilsConvexGrid.h"

namespace {

const char* const kNames[] = {"point",  "polygon", "seglist",     "seglr",       "circle",
                              "vector", "marker",  "range_pulse", "comms_pulse", "grid"};

// The spec without its duration=, which the geometry parsers do not know, and that duration.
std::string takeDuration(const std::string& spec, double& duration) {
  if (!strContains(tolower(spec), "duration")) return spec;
  std::string rest;
  for (const SpecPair& p : splitSpecPairs(spec)) {
    double d = 0;
    if (p.param == "duration" && setDoubleOnString(d, p.value)) {
      duration = d;
      continue;
    }
    if (!rest.empty()) rest += ",";
    rest += p.param.empty() ? p.value : p.param + "=" + p.value;
  }
  return rest;
}

std::optional<GeoShape> parse(ShapeKind kind, const std::string& spec) {
  switch (kind) {
    case ShapeKind::Point: {
      XYPoint p = string_to_point(spec);
      if (p.valid()) return p;
      break;
    }
    case ShapeKind::Polygon: {
      // Viewers draw any simple polygon; behaviors keep to convex ones.
      XYPolygon p = string_to_poly_general(spec);
      if (p.size() > 0) return p;
      break;
    }
    case ShapeKind::SegList: {
      XYSegList s = string_to_seglist(spec);
      if (s.valid()) return s;
      break;
    }
    case ShapeKind::Seglr: {
      XYSeglr s = string_to_seglr(spec);
      if (s.get_seglist().valid()) return s;
      break;
    }
    case ShapeKind::Circle: {
      XYCircle c = string_to_circle(spec);
      if (c.valid()) return c;
      break;
    }
    case ShapeKind::Vector: {
      XYVector v = string_to_vector(spec);
      if (v.valid()) return v;
      break;
    }
    case ShapeKind::Marker: {
      XYMarker m = string_to_marker(spec);
      if (m.valid()) return m;
      break;
    }
    case ShapeKind::RangePulse:
      if (auto p = stringToRangePulse(spec)) return *p;
      break;
    case ShapeKind::CommsPulse:
      if (auto p = stringToCommsPulse(spec)) return *p;
      break;
    case ShapeKind::Grid: {
      XYConvexGrid g = string2ConvexGrid(spec);
      if (g.valid()) return g;
      break;
    }
  }
  return std::nullopt;
}

bool hasDuration(ShapeKind kind) {
  return kind == ShapeKind::RangePulse || kind == ShapeKind::CommsPulse;
}

}  // namespace

const char* kindName(ShapeKind kind) { return kNames[static_cast<int>(kind)]; }

std::optional<ShapeKind> kindOfVariable(const std::string& var) {
  static const std::map<std::string, ShapeKind> vars = {{"VIEW_POINT", ShapeKind::Point},
                                                        {"VIEW_POLYGON", ShapeKind::Polygon},
                                                        {"VIEW_SEGLIST", ShapeKind::SegList},
                                                        {"VIEW_SEGLR", ShapeKind::Seglr},
                                                        {"VIEW_CIRCLE", ShapeKind::Circle},
                                                        {"VIEW_VECTOR", ShapeKind::Vector},
                                                        {"VIEW_MARKER", ShapeKind::Marker},
                                                        {"VIEW_RANGE_PULSE", ShapeKind::RangePulse},
                                                        {"VIEW_COMMS_PULSE", ShapeKind::CommsPulse},
                                                        {"VIEW_COMM_PULSE", ShapeKind::CommsPulse},
                                                        {"VIEW_GRID", ShapeKind::Grid}};
  auto it = vars.find(var);
  if (it == vars.end()) return std::nullopt;
  return it->second;
}

std::string shapeKey(const GeoShape& shape) {
  return std::visit(
      [](const auto& s) -> std::string {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, XYMarker>)
          return s.get_label().empty() ? "" : s.get_type() + "/" + s.get_label();
        else
          return s.get_label();
      },
      shape);
}

std::string GeoShapes::idFor(ShapeKind kind, const std::string& label) {
  if (label.empty()) return std::string(kindName(kind)) + ":#" + uintToString(++unlabeled_serial_);
  return std::string(kindName(kind)) + ":" + label;
}

GeoShapes::Outcome GeoShapes::post(ShapeKind kind, const std::string& spec, double now) {
  double duration = -1;
  const std::string body = hasDuration(kind) ? spec : takeDuration(spec, duration);
  // An erase needs no valid shape: behaviors erase with whatever vertices they have left.
  bool active = true;
  std::string label, type;
  for (const SpecPair& p : splitSpecPairs(body)) {
    if (p.param == "active")
      setBooleanOnString(active, p.value);
    else if (p.param == "label")
      label = stripBlankEnds(p.value);
    else if (p.param == "type")
      type = stripBlankEnds(p.value);
  }
  if (!active && !label.empty())
    return erase(kind, kind == ShapeKind::Marker ? type + "/" + label : label);
  if (!active) return Outcome::Erased;  // an unlabeled erase names nothing to erase
  std::optional<GeoShape> shape = parse(kind, body);
  if (!shape) return Outcome::Bad;
  return add(std::move(*shape), now, duration);
}

GeoShapes::Outcome GeoShapes::postGridDelta(const std::string& spec, double now) {
  // "label=psg,cell=211:x:50,cell=212:x:40": values for cells of a grid already known.
  std::string label;
  std::vector<std::string> cells;
  for (const SpecPair& p : splitSpecPairs(spec)) {
    if (p.param == "label")
      label = stripBlankEnds(p.value);
    else if (p.param == "cell")
      cells.push_back(p.value);
    else
      return Outcome::Bad;
  }
  auto it = entries_.find(std::string(kindName(ShapeKind::Grid)) + ":" + label);
  if (label.empty() || it == entries_.end()) return Outcome::Unknown;
  auto& grid = std::get<XYConvexGrid>(it->second.shape);
  for (const std::string& cell : cells) {
    std::vector<std::string> parts = parseString(cell, ':');
    unsigned int ix = 0;
    if (parts.size() < 3 || !setUIntOnString(ix, parts[0])) return Outcome::Bad;
    for (size_t i = 1; i + 1 < parts.size(); i += 2) {
      double v = 0;
      auto var = grid.varIndex(stripBlankEnds(parts[i]));
      if (!var || !setDoubleOnString(v, parts[i + 1]) || !grid.setValue(ix, *var, v))
        return Outcome::Bad;
    }
  }
  it->second.received = now;
  it->second.version = log_.tick();
  return Outcome::Replaced;
}

GeoShapes::Outcome GeoShapes::add(GeoShape shape, double now, double duration) {
  const ShapeKind kind = kindOf(shape);
  const std::string key = shapeKey(shape);
  const std::string id = idFor(kind, key);
  Entry& e = entries_[id];
  const bool replaced = e.version != 0;
  e.shape = std::move(shape);
  e.received = now;
  e.expires = duration > 0 ? now + duration : -1;
  if (const auto* p = std::get_if<XYRangePulse>(&e.shape))
    e.expires = now + p->duration + p->linger;
  if (const auto* p = std::get_if<XYCommsPulse>(&e.shape)) e.expires = now + p->get_duration();
  e.version = log_.tick();
  if (key.empty()) trimUnlabeled(kind);
  return replaced ? Outcome::Replaced : Outcome::Added;
}

GeoShapes::Outcome GeoShapes::erase(ShapeKind kind, const std::string& label) {
  auto it = entries_.find(std::string(kindName(kind)) + ":" + label);
  if (it == entries_.end()) return Outcome::Unknown;
  log_.removed(it->first);
  entries_.erase(it);
  return Outcome::Erased;
}

void GeoShapes::trimUnlabeled(ShapeKind kind) {
  const std::string prefix = std::string(kindName(kind)) + ":#";
  std::vector<std::map<std::string, Entry>::iterator> unlabeled;
  for (auto it = entries_.lower_bound(prefix); it != entries_.end() && strBegins(it->first, prefix);
       ++it)
    unlabeled.push_back(it);
  if (unlabeled.size() <= kMaxUnlabeled) return;
  // Ids sort as text; the oldest is the one with the lowest version.
  auto oldest = unlabeled.front();
  for (auto it : unlabeled)
    if (it->second.version < oldest->second.version) oldest = it;
  log_.removed(oldest->first);
  entries_.erase(oldest);
}

size_t GeoShapes::expire(double now) {
  size_t n = 0;
  for (auto it = entries_.begin(); it != entries_.end();) {
    if (it->second.expires >= 0 && now > it->second.expires) {
      log_.removed(it->first);
      it = entries_.erase(it);
      ++n;
    } else {
      ++it;
    }
  }
  return n;
}

void GeoShapes::clear() {
  for (const auto& [id, e] : entries_) log_.removed(id);
  entries_.clear();
}

size_t GeoShapes::count(ShapeKind kind) const {
  size_t n = 0;
  for (const auto& [id, e] : entries_)
    if (kindOf(e.shape) == kind) ++n;
  return n;
}

const GeoShapes::Entry* GeoShapes::find(ShapeKind kind, const std::string& label) const {
  auto it = entries_.find(std::string(kindName(kind)) + ":" + label);
  return it == entries_.end() ? nullptr : &it->second;
}
