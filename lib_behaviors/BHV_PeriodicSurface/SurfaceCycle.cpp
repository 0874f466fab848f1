#include "SurfaceCycle.h"

#include <algorithm>

std::string surfaceModeName(SurfaceMode mode) {
  switch (mode) {
    case SurfaceMode::Waiting:
      return "WAITING";
    case SurfaceMode::AscendingBlocked:
      return "ASCENDING_BLOCKED";
    case SurfaceMode::Ascending:
      return "ASCENDING";
    case SurfaceMode::AtSurface:
      return "AT_SURFACE";
  }
  return "";
}

void SurfaceCycle::restartPeriod(double now) {
  m_mode = SurfaceMode::Waiting;
  m_period_start = now;
}

SurfaceMode SurfaceCycle::update(double now, bool running, std::optional<double> depth,
                                 bool marked) {
  m_ascent_began = false;
  if (!m_started) {
    m_started = true;
    restartPeriod(now);
  }
  // Only a mark seen once at the surface is the awaited event: one that arrives during the
  // ascent is not a fix obtained at the surface.
  if (m_mode == SurfaceMode::AtSurface &&
      (marked || now - m_surface_start >= m_max_time_at_surface))
    restartPeriod(now);
  // Each case may hand over to the next within one iteration, so an expired clock with the
  // conditions met ascends at once, as the vehicle would otherwise lose an iteration.
  if (m_mode == SurfaceMode::Waiting && now - m_period_start >= m_period)
    m_mode = SurfaceMode::AscendingBlocked;
  if (m_mode == SurfaceMode::AscendingBlocked && running) {
    m_mode = SurfaceMode::Ascending;
    m_ascent_began = true;
  }
  if (m_mode == SurfaceMode::Ascending) {
    if (!running) {
      m_mode = SurfaceMode::AscendingBlocked;
    } else if (depth && *depth <= m_surface_depth) {
      m_mode = SurfaceMode::AtSurface;
      m_surface_start = now;
    }
  }
  return m_mode;
}

double SurfaceCycle::pendingSecs(double now) const {
  if (m_mode != SurfaceMode::Waiting) return 0;
  return std::max(0.0, m_period - (now - m_period_start));
}

double SurfaceCycle::secsAtSurface(double now) const {
  return m_mode == SurfaceMode::AtSurface ? now - m_surface_start : 0;
}
