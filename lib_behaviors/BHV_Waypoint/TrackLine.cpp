#include "TrackLine.h"

#include "GeomUtils.h"

XYPoint trackLinePoint(const XYPoint& prev, const XYPoint& next, double osx, double osy,
                       double lead, double lead_damper) {
  double px = 0;
  double py = 0;
  perpSegIntPt(prev.x(), prev.y(), next.x(), next.y(), osx, osy, px, py);
  double effective = lead;
  const double off_line = distPointToPoint(osx, osy, px, py);
  if (lead_damper > 0 && off_line < lead_damper) effective *= 1 + 2 * (1 - off_line / lead_damper);
  const double remaining = distPointToPoint(px, py, next.x(), next.y());
  if (remaining <= effective) return XYPoint(next.x(), next.y());
  const double f = effective / remaining;
  return XYPoint(px + f * (next.x() - px), py + f * (next.y() - py));
}
