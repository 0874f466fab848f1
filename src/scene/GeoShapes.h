// The geometric objects a viewer draws (users guide 46.8, ch. 71), kept as the VIEW_*
// postings describe them:
//   - each kind is keyed by label: a new posting with a known label replaces the old object
//     (whichever community sent it); unlabeled objects are kept side by side, at most
//     kMaxUnlabeled per kind, the oldest dropped first;
//   - a posting with active=false erases the object with its label (and is not kept);
//   - an object with duration=D is dropped D seconds after it arrived unless a posting with
//     its label came since (every kind; the original does it for points and circles);
//   - range and comms pulses are dropped when their own duration is over.
// Times are the caller's (MOOS time live, log time in a replay).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>

#include "ChangeLog.h"
#include "XYCircle.h"
#include "XYCommsPulse.h"
#include "XYConvexGrid.h"
#include "XYMarker.h"
#include "XYPoint.h"
#include "XYPolygon.h"
#include "XYRangePulse.h"
#include "XYSegList.h"
#include "XYSeglr.h"
#include "XYVector.h"

enum class ShapeKind {
  Point,
  Polygon,
  SegList,
  Seglr,
  Circle,
  Vector,
  Marker,
  RangePulse,
  CommsPulse,
  Grid
};

// In ShapeKind order.
using GeoShape = std::variant<XYPoint, XYPolygon, XYSegList, XYSeglr, XYCircle, XYVector, XYMarker,
                              XYRangePulse, XYCommsPulse, XYConvexGrid>;

inline ShapeKind kindOf(const GeoShape& s) { return static_cast<ShapeKind>(s.index()); }
// "point", "polygon", "seglist", "seglr", "circle", "vector", "marker", "range_pulse",
// "comms_pulse", "grid": the names of the geo attributes (point_viewable_all...).
const char* kindName(ShapeKind kind);
// The kind a VIEW_* variable carries (VIEW_POINT, VIEW_COMMS_PULSE...); nothing for others.
std::optional<ShapeKind> kindOfVariable(const std::string& var);

class GeoShapes {
 public:
  static constexpr size_t kMaxUnlabeled = 1000;

  struct Entry {
    GeoShape shape;
    double received = 0;
    double expires = -1;  // < 0: never
    uint64_t version = 0;
  };
  enum class Outcome { Added, Replaced, Erased, Unknown, Bad };

  explicit GeoShapes(ChangeLog& log) : log_(log) {}

  // Parses one posting of a VIEW_* kind. VIEW_GRID_DELTA updates cells of a known grid.
  Outcome post(ShapeKind kind, const std::string& spec, double now);
  Outcome postGridDelta(const std::string& spec, double now);
  // Adds an object built elsewhere (markers from the configuration, shapes from an alog).
  Outcome add(GeoShape shape, double now, double duration = -1);
  // Drops the objects whose duration has passed; returns how many.
  size_t expire(double now);
  void clear();

  // Keyed by item id "<kind>:<label>" (unlabeled ones "<kind>:#<n>").
  const std::map<std::string, Entry>& entries() const { return entries_; }
  size_t size() const { return entries_.size(); }
  size_t count(ShapeKind kind) const;
  const Entry* find(ShapeKind kind, const std::string& label) const;

 private:
  std::string idFor(ShapeKind kind, const std::string& label);
  Outcome erase(ShapeKind kind, const std::string& label);
  void trimUnlabeled(ShapeKind kind);

  ChangeLog& log_;
  std::map<std::string, Entry> entries_;
  uint64_t unlabeled_serial_ = 0;
};

// The label a shape is keyed by (a marker's is "<type>/<label>").
std::string shapeKey(const GeoShape& shape);
