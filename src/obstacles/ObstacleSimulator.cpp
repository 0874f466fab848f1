#include "ObstacleSimulator.h"

#include <algorithm>
#include <cmath>

#include "AngleUtils.h"
#include "GeomUtils.h"
#include "MBUtils.h"
#include "NodeRecord.h"
#include "ObstacleGenerator.h"

ObstacleSimulator::ObstacleSimulator(ObstacleSimSettings settings, ObstacleField field,
                                     unsigned int seed)
    : m_settings(std::move(settings)), m_field(std::move(field)), m_rng(seed) {
  takeField(m_field.obstacles);
}

void ObstacleSimulator::takeField(std::vector<ObstacleSpec> specs) {
  m_obstacles.clear();
  const double lo = m_settings.min_duration;
  const double hi = std::max(m_settings.max_duration, lo);
  std::uniform_real_distribution<double> duration(lo, hi);
  for (ObstacleSpec& s : specs) {
    // Each obstacle keeps one random duration (to 0.01 s) for all its posts.
    s.duration = lo >= 0 ? std::round(duration(m_rng) * 100) / 100 : -1;
    m_obstacles.push_back(Obstacle{std::move(s), 0, 0});
  }
  for (const Obstacle& o : m_obstacles) {
    const std::string& label = o.spec.label();
    unsigned int id = 0;
    if (strBegins(label, "ob_") && setUIntOnString(id, label.substr(3)))
      m_next_id = std::max(m_next_id, id + 1);
  }
}

Postings ObstacleSimulator::startupPostings() const {
  Postings out;
  if (!m_settings.obstacle_file.empty())
    out.push_back(Posting::text("PLOGGER_CMD", "COPY_FILE_REQUEST = " + m_settings.obstacle_file));
  out.push_back(Posting::number("UFOS_MIN_RNG", m_field.min_range));
  return out;
}

bool ObstacleSimulator::handleNodeReport(const std::string& report) {
  const auto r = stringToNodeRecord(report);
  if (!r || !r->x || !r->y) return false;
  const std::string name = tolower(r->name);
  if (!m_vehicles.count(name)) m_repost = true;
  Vehicle& v = m_vehicles[name];
  v.x = *r->x;
  v.y = *r->y;
  if (!r->color.empty()) v.color = r->color;
  return true;
}

bool ObstacleSimulator::handlePointSize(const std::string& value) {
  const std::string v = tolower(stripBlankEnds(value));
  if (v == "bigger") {
    m_settings.point_size += 1;
    return true;
  }
  if (v == "smaller") {
    m_settings.point_size = std::max(1.0, m_settings.point_size - 1);
    return true;
  }
  return setPosDoubleOnString(m_settings.point_size, v);
}

bool ObstacleSimulator::handleDrift(const std::string& value) {
  std::string rest = value;
  const std::string heading = biteStringX(rest, ',');
  double h = 0, v = 0;
  if (!setDoubleOnString(h, heading) || !setNonNegDoubleOnString(v, stripBlankEnds(rest)))
    return false;
  m_settings.drift_heading = angle360(h);
  m_settings.drift_speed = v;
  return true;
}

void ObstacleSimulator::drift(double now) {
  const double dt = m_drift_time < 0 ? 0 : now - m_drift_time;
  m_drift_time = now;
  const double d = m_settings.drift_speed * dt;
  if (d <= 0) return;
  double dx = 0, dy = 0;
  projectPoint(m_settings.drift_heading, d, 0, 0, dx, dy);
  for (Obstacle& o : m_obstacles) {
    o.spec.poly.shift_horz(dx);
    o.spec.poly.shift_vert(dy);
  }
  m_drifted += d;
  if (m_drifted >= m_settings.drift_repost) m_repost = true;
}

double ObstacleSimulator::minRegionRange() const {
  if (m_vehicles.empty() || m_field.region.size() < 3) return -1;
  double least = -1;
  for (const auto& [name, v] : m_vehicles) {
    const double d = m_field.region.dist_to_poly(v.x, v.y);
    if (least < 0 || d < least) least = d;
  }
  return least;
}

Postings ObstacleSimulator::iterate(double now) {
  Postings out;
  if (!m_started) {
    m_started = true;
    m_reset_time = now;
    m_repost = true;
  }
  if (m_settings.reset_interval > 0 && now - m_reset_time >= m_settings.reset_interval)
    m_reset_pending = true;
  const double range = minRegionRange();
  const bool clear = range < 0 || range >= m_settings.reset_range;
  m_newly_exited = clear && !m_was_clear;
  m_was_clear = clear;
  if (m_reset_pending && clear && resetNow(now, out)) m_repost = true;
  drift(now);

  if (m_settings.refresh_interval > 0 && now - m_last_post >= m_settings.refresh_interval)
    m_repost = true;
  if (m_repost) {
    m_repost = false;
    m_last_post = now;
    m_drifted = 0;
    postAll(out);
  }
  if (m_settings.post_points) postPoints(out);
  return out;
}

bool ObstacleSimulator::resetNow(double now, Postings& out) {
  m_reset_pending = false;
  m_reset_time = now;
  ObstacleGenSpec gen;
  gen.region = m_field.region;
  gen.amount = static_cast<unsigned int>(m_obstacles.size());
  gen.min_size = m_field.min_size;
  gen.max_size = std::max(m_field.max_size, m_field.min_size);
  gen.min_range = m_field.min_range;
  gen.snap = 1;
  gen.first_id = m_settings.reuse_ids ? 0 : m_next_id;
  if (!checkGenSpec(gen).empty()) return false;
  std::vector<ObstacleSpec> fresh = generateObstacles(gen, m_rng);
  if (fresh.empty()) return false;
  // Old drawings go; with new labels the old ones would linger in the viewer.
  if (m_settings.post_visuals)
    for (const Obstacle& o : m_obstacles)
      out.push_back(Posting::text("VIEW_POLYGON", erasedPolygonSpec(o.spec.label())));
  takeField(std::move(fresh));
  ++m_reset_total;
  return true;
}

void ObstacleSimulator::postAll(Postings& out) {
  if (m_settings.post_visuals) {
    for (const Obstacle& o : m_obstacles)
      out.push_back(Posting::text(
          "VIEW_POLYGON", polygonViewSpec(o.spec.poly, o.spec.label(), m_settings.poly_style)));
    if (m_settings.draw_region && m_field.region.size() >= 3) {
      PolygonStyle region;
      region.edge_color = m_settings.region_edge_color;
      region.vertex_color = m_settings.region_vertex_color;
      out.push_back(
          Posting::text("VIEW_POLYGON", polygonViewSpec(m_field.region, "obs_region", region)));
    }
    ++m_viewables_posted;
  }
  for (Obstacle& o : m_obstacles) {
    const std::string spec = o.spec.spec(5);
    out.push_back(Posting::text("KNOWN_OBSTACLE", spec));
    if (!m_settings.post_points) {
      out.push_back(Posting::text("GIVEN_OBSTACLE", spec));
      ++o.given_posted;
    }
  }
  ++m_obstacles_posted;
}

void ObstacleSimulator::postPoints(Postings& out) {
  std::uniform_real_distribution<double> unit(0, 1);
  for (const auto& [name, v] : m_vehicles) {
    for (Obstacle& o : m_obstacles) {
      const XYPolygon& poly = o.spec.poly;
      if (poly.dist_to_poly(v.x, v.y) > m_settings.sensor_range) continue;
      // Line of sight: a ray from the vehicle at a random bearing within the obstacle's
      // angular span, and the point where it first meets the obstacle's edge.
      const double centre = relAng(v.x, v.y, poly.get_centroid_x(), poly.get_centroid_y());
      double lo = 0, hi = 0;
      for (unsigned int i = 0; i < poly.size(); ++i) {
        const double rel = angle180(relAng(v.x, v.y, poly.get_vx(i), poly.get_vy(i)) - centre);
        lo = std::min(lo, rel);
        hi = std::max(hi, rel);
      }
      const bool inside = poly.contains(v.x, v.y);
      for (unsigned int k = 0; k < m_settings.rate_points; ++k) {
        double px = poly.get_centroid_x(), py = poly.get_centroid_y();
        if (!inside) {
          const double bearing = angle360(centre + lo + unit(m_rng) * (hi - lo));
          const double d = poly.dist_to_poly(v.x, v.y, bearing);
          if (d < 0) continue;
          projectPoint(bearing, d, v.x, v.y, px, py);
        }
        const std::string pt = "x=" + doubleToStringX(px, 2) + ",y=" + doubleToStringX(py, 2);
        out.push_back(
            Posting::text("TRACKED_FEATURE_" + toupper(name), pt + ",key=" + o.spec.label()));
        ++o.points_posted;
        if (m_settings.post_visuals) {
          const std::string color = v.color.empty() ? "white" : v.color;
          out.push_back(Posting::text(
              "VIEW_POINT", pt + ",label=" + name + "_pt_" + uintToString(m_point_count++ % 500) +
                                ",vertex_color=" + color + ",vertex_size=" +
                                doubleToStringX(m_settings.point_size) + ",duration=10"));
        }
      }
    }
  }
}
