// The orbit logic of BHV_Loiter (guide ch. 26): which polygon vertex to head for, in which
// direction, and whether the vehicle is acquiring the polygon or circling it (§26.4).
// Arrival at a vertex (capture and slip radius) is WaypointEngine's, so Loiter and Waypoint
// count hits the same way.
#pragma once

#include <string>

#include "WaypointEngine.h"
#include "XYPoint.h"
#include "XYPolygon.h"

class LoiterEngine {
 public:
  // The polygon must be convex (string_to_poly guarantees it). A new polygon is a new
  // assignment: acquisition starts over.
  void setPolygon(const XYPolygon& poly);
  void setClockwise(bool clockwise);
  // Moves the polygon so its centroid is at (x,y); also a new assignment.
  void setCenter(double x, double y);
  void setAcquireDist(double d) { m_acquire_dist = d; }
  // Values outside [0,100] are clipped (guide §26.3.6).
  void setSpiralFactor(double f);
  void setCaptureRadius(double r) { m_engine.setCaptureRadius(r); }
  void setSlipRadius(double r) { m_engine.setSlipRadius(r); }
  // Acquisition starts over, e.g. when the behavior becomes non-idle.
  void resetAcquire() {
    m_acquire = true;
    m_stable_once = false;
    m_approach_chosen = false;
  }

  // One position report: updates the zone, mode and target vertex, and counts an arrival.
  void update(double osx, double osy);

  bool empty() const { return m_poly.size() == 0; }
  const XYPolygon& getPolygon() const { return m_poly; }
  bool isClockwise() const { return m_clockwise; }
  bool inAcquireMode() const { return m_acquire; }
  // stable, acquiring_external, acquiring_internal, recovering_external, recovering_internal.
  std::string getMode() const;
  // The target vertex, by its index in the traversal order (the polygon reversed for the
  // other direction), as the original's LOITER_INDEX counts.
  unsigned int getCurrVertex() const;
  // The polygon in traversal order, as the original's VIEW_POLYGON shows it.
  XYPolygon getTraversalPolygon() const;
  XYPoint getTarget() const;
  unsigned int getCaptureHits() const { return m_capture_hits; }
  unsigned int getNonmonoHits() const { return m_nonmono_hits; }
  // Distance to the polygon, 0 inside or on it.
  double getDistToPoly() const { return m_dist_to_poly; }

  // The direction for `clockwise = best`. From outside the polygon, the one whose
  // smoothest entry turns least onto the polygon, as the original chooses (Delta: from
  // (0,0) heading 180 it loiters clockwise, entering at (38,-72) with a 28 degree turn
  // where counter-clockwise needs 44). Otherwise, and on a tie, the sense in which the
  // heading turns about the polygon's centre, clockwise when it heads straight at it.
  static bool bestClockwise(const XYPolygon& poly, double osx, double osy, double heading);

 private:
  void rebuildOrder();
  unsigned int approachExternal(double osx, double osy) const;
  // The entry vertex (index in `order`) with the least turn onto the next edge from
  // (osx,osy), for traversal in `order` in the given direction; `turn` gets that turn.
  static unsigned int smoothestEntry(const XYSegList& order, bool clockwise, double osx, double osy,
                                     double& turn);
  unsigned int approachInternal(double osx, double osy) const;

  XYPolygon m_poly;
  WaypointEngine m_engine;  // the vertices in traversal order, cycling forever
  bool m_clockwise = true;
  bool m_order_reversed = false;
  double m_acquire_dist = 10;
  double m_spiral_factor = 0;

  bool m_acquire = true;
  bool m_stable_once = false;      // reached the polygon since acquisition started over
  bool m_internal = false;         // inside the polygon at the last update
  bool m_approach_chosen = false;  // an approach vertex was picked in this acquisition
  unsigned int m_capture_hits = 0;
  unsigned int m_nonmono_hits = 0;
  double m_dist_to_poly = 0;
};
