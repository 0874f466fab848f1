#include "ObstacleManager.h"

#include <cmath>

#include "MBUtils.h"
#include "PolygonView.h"

namespace {
bool samePolygon(const XYPolygon& a, const XYPolygon& b) {
  if (a.size() != b.size()) return false;
  for (unsigned int i = 0; i < a.size(); ++i)
    if (std::abs(a.get_vx(i) - b.get_vx(i)) > 1e-9 || std::abs(a.get_vy(i) - b.get_vy(i)) > 1e-9)
      return false;
  return true;
}
}  // namespace

ObstacleManager::ObstacleManager(ObstacleManagerSettings settings)
    : m_settings(std::move(settings)) {
  for (const ObstacleSpec& g : m_settings.given_obstacles) {
    Record& r = m_obstacles[g.label()];
    r.poly = g.poly;
    r.source = Record::Source::Config;
    r.version = 1;
  }
}

void ObstacleManager::setOwnship(std::optional<double> x, std::optional<double> y) {
  if (x) m_nav_x = x;
  if (y) m_nav_y = y;
}

bool ObstacleManager::handleGivenObstacle(const std::string& text, double now, std::string& why) {
  const auto spec = parseObstacleSpec(text);
  if (!spec) return why = "not a convex polygon", false;
  if (spec->label().empty()) return why = "no label", false;
  const double max = m_settings.given_max_duration;
  if (max >= 0) {
    if (spec->duration < 0) return why = "no duration (given_max_duration is on)", false;
    if (spec->duration > max)
      return why = "duration over given_max_duration (" + doubleToStringX(max) + ")", false;
  }
  Record& r = m_obstacles[spec->label()];
  if (r.source == Record::Source::Config) return true;  // the mission file's shape wins
  r.source = Record::Source::Mail;
  r.poly = spec->poly;
  r.expires = spec->duration >= 0 ? now + spec->duration : -1;
  // Every message counts as an update, so an obstacle in range is announced again.
  ++r.version;
  return true;
}

void ObstacleManager::handleTrackedFeature(const std::string& text, double now) {
  ++m_points_received;
  double x = 0, y = 0;
  bool have_x = false, have_y = false;
  std::string label;
  for (const std::string& part : parseString(text, ',')) {
    std::string value = part;
    const std::string param = tolower(biteStringX(value, '='));
    if (param == "x")
      have_x = setDoubleOnString(x, value);
    else if (param == "y")
      have_y = setDoubleOnString(y, value);
    else if (param == "label" || param == "key")
      label = value;
  }
  if (!have_x || !have_y || label.empty()) {
    ++m_points_invalid;
    return;
  }
  if (m_settings.ignore_range > 0 && haveNav() &&
      std::hypot(x - *m_nav_x, y - *m_nav_y) > m_settings.ignore_range) {
    ++m_points_ignored;
    return;
  }
  Record& r = m_obstacles[label];
  if (r.source != Record::Source::Points) return;  // a given obstacle of that label wins
  r.cluster.addPoint(x, y, now, m_settings.max_pts_per_cluster);
}

bool ObstacleManager::handleAlertRequest(const std::string& text) {
  auto a = parseObstacleAlert(text, "", m_settings.alert_range);
  if (!a) return false;
  m_request = *a;
  return true;
}

Postings ObstacleManager::startupPostings() { return {Posting::text("OBM_CONNECT", "true")}; }

unsigned int ObstacleManager::clusterCount() const {
  unsigned int n = 0;
  for (const auto& [label, r] : m_obstacles)
    if (r.source == Record::Source::Points) ++n;
  return n;
}

Postings ObstacleManager::iterate(double now) {
  Postings out;
  // Expiry: mail obstacles not refreshed in time, clusters whose points all aged out.
  for (auto it = m_obstacles.begin(); it != m_obstacles.end();) {
    Record& r = it->second;
    bool gone = false;
    if (r.source == Record::Source::Mail) {
      gone = r.expires >= 0 && now > r.expires;
    } else if (r.source == Record::Source::Points) {
      r.cluster.dropOld(now, m_settings.max_age_per_point);
      if (r.cluster.empty()) {
        gone = true;
        ++m_clusters_released;
      } else {
        XYPolygon poly = r.cluster.polygon(m_settings.shape);
        poly.set_label(it->first);
        if (!samePolygon(poly, r.poly)) {
          r.poly = poly;
          ++r.version;
        }
      }
    }
    if (gone) {
      out.push_back(Posting::text("OBM_RESOLVED", it->first));
      if (m_settings.post_view_polys && r.viewed_in_range)
        out.push_back(Posting::text("VIEW_POLYGON", erasedPolygonSpec(it->first)));
      it = m_obstacles.erase(it);
    } else {
      ++it;
    }
  }
  if (!haveNav()) return out;

  double least = -1;
  for (auto& [label, r] : m_obstacles) {
    r.dist = r.poly.size() >= 3 ? r.poly.dist_to_poly(*m_nav_x, *m_nav_y) : -1;
    if (r.dist >= 0 && (least < 0 || r.dist < least)) least = r.dist;
  }
  if (least >= 0 && (m_min_dist_ever < 0 || least < m_min_dist_ever)) {
    m_min_dist_ever = least;
    out.push_back(Posting::number("OBM_MIN_DIST_EVER", least));
  }
  for (const ObstacleAlert& g : m_settings.general_alerts) alertAll(g, out);
  if (m_request) alertAll(*m_request, out);

  const double range = alertRange();
  for (auto& [label, r] : m_obstacles) {
    if (r.dist < 0) continue;
    const bool close = r.dist < range;
    if (m_settings.post_dist_to_polys == DistPosting::All ||
        (m_settings.post_dist_to_polys == DistPosting::Close && close))
      out.push_back(
          Posting::text("OBM_DIST_TO_OBJ", toupper(label) + "," + doubleToString(r.dist, 1)));
    if (m_settings.post_view_polys) {
      // Re-drawn on a change, and on coming back within range.
      if (r.version != r.version_viewed || (close && !r.viewed_in_range)) postView(label, r, out);
      r.viewed_in_range = close;
    }
  }
  return out;
}

void ObstacleManager::alertAll(const ObstacleAlert& alert, Postings& out) {
  for (auto& [label, r] : m_obstacles) {
    if (r.dist < 0) continue;
    auto& [was_in_range, version] = r.alerted[alert.update_var];
    const bool in_range = r.dist < alert.alert_range;
    if (in_range && (!was_in_range || version != r.version)) {
      out.push_back(Posting::text(alert.update_var, alert.alertFor(r.poly)));
      version = r.version;
    }
    was_in_range = in_range;
  }
}

void ObstacleManager::postView(const std::string& label, Record& r, Postings& out) {
  const size_t count = m_obstacles.size();
  PolygonStyle style;
  style.edge_color = m_settings.obstacles_color;
  style.vertex_color = m_settings.obstacles_color;
  style.fill_color = m_settings.obstacles_color;
  style.label_color = "white";
  style.vertex_size = 1;
  style.edge_size = 1;
  style.fill_transparency = 0.1;
  // Many polygons: ask the viewer for less work (labels, then shading, then vertices off).
  if (count > m_settings.poly_label_thresh) style.label_color = "invisible";
  if (count > m_settings.poly_shade_thresh) style.fill_color = "invisible";
  if (count > m_settings.poly_vertex_thresh) style.vertex_size = 0;
  out.push_back(Posting::text("VIEW_POLYGON", polygonViewSpec(r.poly, label, style, 2)));
  r.version_viewed = r.version;
}
