// The point sequencing of BHV_Waypoint (guide ch. 23.5-23.7): which waypoint is next, when
// it counts as reached (capture radius, slip radius, capture line), order and repeats.
#pragma once

#include "XYPoint.h"
#include "XYSegList.h"

class WaypointEngine {
 public:
  enum class Status { EmptySegList, InTransit, Advanced, Cycled, Completed };
  enum class CaptureLine { Off, On, Absolute };

  // Resets the traversal: first point, no hits, no cycles.
  void setSegList(const XYSegList& points);
  // Reversed lists start from the last point; toggle reverses after every cycle.
  void setReverse(bool reverse);
  void setToggle(bool toggle) { m_toggle = toggle; }
  // Extra passes after the first; `forever` ignores the count.
  void setRepeat(unsigned int repeat) { m_repeat = repeat; }
  void setRepeatForever(bool forever) { m_forever = forever; }
  void setCaptureRadius(double r) { m_capture_radius = r; }
  void setSlipRadius(double r) { m_slip_radius = r; }
  void setCaptureLine(CaptureLine mode) { m_capture_line = mode; }
  // Where the leg to the current point starts: the last point reached, or the vehicle's
  // position when the behavior first ran (for the first point).
  void setPrevPoint(double x, double y) { m_prev = XYPoint(x, y); }
  // Back to the first point with no cycles or hits, keeping the list and settings.
  void reset();
  // Makes point `i` (in visiting order) the current one, as if just starting toward it;
  // out of range is ignored. Loiter uses it to enter its polygon at the best vertex.
  void setCurrIndex(unsigned int i);

  // One position report: records the closest approach to the current point and decides
  // whether it was reached. Advanced/Cycled/Completed mean it was, and the new current
  // point (for Cycled, the first again) is in place. After Completed getCycles() tells the
  // passes made; reset() starts over.
  Status setNextWaypoint(double osx, double osy);

  bool empty() const { return m_points.size() == 0; }
  unsigned int size() const { return m_points.size(); }
  unsigned int getCurrIndex() const { return m_index; }
  XYPoint getPoint() const { return m_points.get_point(m_index); }
  const XYPoint& getPrevPoint() const { return m_prev; }
  const XYSegList& getSegList() const { return m_points; }
  unsigned int getCycles() const { return m_cycles; }
  unsigned int getCaptureHits() const { return m_capture_hits; }
  unsigned int getTotalHits() const { return m_capture_hits + m_slip_hits; }

 private:
  bool reached(double osx, double osy, double dist);

  XYSegList m_original;
  XYSegList m_points;  // in visiting order
  bool m_reverse = false;
  bool m_toggle = false;
  unsigned int m_repeat = 0;
  bool m_forever = false;
  double m_capture_radius = 3;
  double m_slip_radius = 15;
  CaptureLine m_capture_line = CaptureLine::Off;

  unsigned int m_index = 0;
  unsigned int m_cycles = 0;
  unsigned int m_capture_hits = 0;
  unsigned int m_slip_hits = 0;
  double m_closest = -1;  // closest approach to the current point so far; -1 = none yet
  XYPoint m_prev;
};
