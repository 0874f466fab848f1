// The four modes of BHV_PeriodicSurface (guide ch. 28.3, Figure 97) and the clocks that
// move between them, apart from the behavior so they can be tested on their own.
#pragma once

#include <optional>
#include <string>

enum class SurfaceMode { Waiting, AscendingBlocked, Ascending, AtSurface };
// "WAITING", "ASCENDING_BLOCKED", "ASCENDING", "AT_SURFACE".
std::string surfaceModeName(SurfaceMode mode);

// WAITING: the period clock counts down, whatever the run conditions. When it expires:
// ASCENDING if the behavior is running, else ASCENDING_BLOCKED until it is. ASCENDING falls
// back to ASCENDING_BLOCKED when the conditions drop, and becomes AT_SURFACE once the depth
// is at or above the surface depth. AT_SURFACE waits for the mark event, at most
// max_time_at_surface, then the period clock restarts in WAITING.
class SurfaceCycle {
 public:
  void setPeriod(double secs) { m_period = secs; }
  void setMaxTimeAtSurface(double secs) { m_max_time_at_surface = secs; }
  void setSurfaceDepth(double depth) { m_surface_depth = depth; }

  // One helm iteration at time `now`. The first call starts the period clock. `running`:
  // the behavior's run conditions hold; `depth`: the observed depth if known; `marked`:
  // the mark variable changed since the previous iteration.
  SurfaceMode update(double now, bool running, std::optional<double> depth, bool marked);

  SurfaceMode mode() const { return m_mode; }
  // True when the last update() entered ASCENDING, the moment the ascent is planned.
  bool ascentBegan() const { return m_ascent_began; }
  // Seconds left on the period clock (0 outside WAITING).
  double pendingSecs(double now) const;
  // Seconds in AT_SURFACE so far (0 outside it).
  double secsAtSurface(double now) const;

 private:
  void restartPeriod(double now);

  double m_period = 300;
  double m_max_time_at_surface = 300;
  double m_surface_depth = 0;

  SurfaceMode m_mode = SurfaceMode::Waiting;
  bool m_started = false;
  bool m_ascent_began = false;
  double m_period_start = 0;
  double m_surface_start = 0;
};
