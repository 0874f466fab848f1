#include "PointCluster.h"

#include "ConvexHull.h"
#include "ShapePatterns.h"

void PointCluster::addPoint(double x, double y, double time, unsigned int max_points) {
  m_points.push_back({x, y, time});
  while (m_points.size() > max_points && !m_points.empty()) m_points.pop_front();
}

bool PointCluster::dropOld(double now, double max_age) {
  bool dropped = false;
  while (!m_points.empty() && now - m_points.front().time > max_age) {
    m_points.pop_front();
    dropped = true;
  }
  return dropped;
}

XYPolygon PointCluster::polygon(const ClusterShape& shape) const {
  if (m_points.empty()) return XYPolygon();
  if (shape.lasso) {
    double sx = 0, sy = 0;
    for (const Point& p : m_points) {
      sx += p.x;
      sy += p.y;
    }
    const double n = static_cast<double>(m_points.size());
    return buildRadialPoly(sx / n, sy / n, shape.lasso_radius, shape.lasso_points);
  }
  XYSegList pts;
  for (const Point& p : m_points) pts.add_vertex(p.x, p.y);
  return convexHull(pts);
}
