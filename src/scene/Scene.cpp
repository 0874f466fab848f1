#include "Scene.h"

#include <cmath>
#include <limits>

#include "MBUtils.h"

namespace {

void addNames(std::vector<std::string>& to, const std::string& names) {
  for (const std::string& n : parseString(names, ','))
    if (!stripBlankEnds(n).empty()) to.push_back(tolower(stripBlankEnds(n)));
}

}  // namespace

void Scene::addIgnoreNames(const std::string& names) { addNames(ignore_, names); }
void Scene::addMatchNames(const std::string& names) { addNames(match_, names); }

bool Scene::namePasses(const std::string& name) const {
  const std::string n = tolower(name);
  for (const std::string& i : ignore_)
    if (n == i) return false;
  if (match_.empty()) return true;
  for (const std::string& m : match_)
    if (n == m) return true;
  return false;
}

const std::vector<std::string>& Scene::variables() {
  static const std::vector<std::string> vars = {
      "NODE_REPORT",      "NODE_REPORT_LOCAL", "TRAIL_RESET", "VIEW_POINT",     "VIEW_POLYGON",
      "VIEW_SEGLIST",     "VIEW_SEGLR",        "VIEW_CIRCLE", "VIEW_VECTOR",    "VIEW_MARKER",
      "VIEW_RANGE_PULSE", "VIEW_COMMS_PULSE",  "VIEW_GRID",   "VIEW_GRID_DELTA"};
  return vars;
}

Scene::Mail Scene::handleMail(const std::string& var, const std::string& value,
                              const std::string& community, double now) {
  last_time_ = std::max(last_time_, now);
  if (var == "NODE_REPORT" || var == "NODE_REPORT_LOCAL" || var == "NODE_REPORT_UNC")
    return handleNodeReport(value, now);
  if (var == "TRAIL_RESET") {
    resetTrails(vehicles_.count(stripBlankEnds(value)) ? stripBlankEnds(value) : "");
    return Mail::Used;
  }
  if (var == "VIEW_GRID_DELTA" || var == "VIEW_GRID_CONFIG" || kindOfVariable(var)) {
    if (!community.empty() && !namePasses(community)) return Mail::Filtered;
    GeoShapes::Outcome o = var == "VIEW_GRID_DELTA" ? shapes_.postGridDelta(value, now)
                           : var == "VIEW_GRID_CONFIG"
                               ? shapes_.post(ShapeKind::Grid, value, now)
                               : shapes_.post(*kindOfVariable(var), value, now);
    return o == GeoShapes::Outcome::Bad ? Mail::Bad : Mail::Used;
  }
  return Mail::NotMine;
}

std::optional<std::pair<double, double>> Scene::toLocal(double lat, double lon) const {
  double north = 0, east = 0;
  if (!geodesy_.IsInitialised() || !geodesy_.LatLong2LocalUTM(lat, lon, north, east))
    return std::nullopt;
  return std::make_pair(east, north);
}

Scene::Mail Scene::handleNodeReport(const std::string& report, double now) {
  std::optional<NodeRecord> rec = stringToNodeRecord(report);
  if (!rec) return Mail::Bad;
  std::optional<std::pair<double, double>> pos;
  if (rec->x && rec->y)
    pos = std::make_pair(*rec->x, *rec->y);
  else if (rec->lat && rec->lon)
    pos = toLocal(*rec->lat, *rec->lon);
  if (!pos || !std::isfinite(pos->first) || !std::isfinite(pos->second)) return Mail::Bad;
  if (!namePasses(rec->name)) return Mail::Filtered;
  last_time_ = std::max(last_time_, now);
  Vehicle& v = vehicles_[rec->name];
  v.record = std::move(*rec);
  v.x = pos->first;
  v.y = pos->second;
  v.received = now;
  v.trail.emplace_back(v.x, v.y);
  ++v.trail_added;
  while (v.trail.size() > static_cast<size_t>(std::max(0, settings_.trails_length)))
    v.trail.pop_front();
  v.version = log_.tick();
  if (active_.empty()) active_ = v.record.name;
  return Mail::Used;
}

void Scene::update(double now) {
  last_time_ = std::max(last_time_, now);
  shapes_.expire(now);
  if (warp_ <= 1) return;  // field vehicles stay until the user removes them
  const double limit = settings_.stale_report_thresh + settings_.stale_remove_thresh;
  for (auto it = vehicles_.begin(); it != vehicles_.end();) {
    if (now - it->second.received > limit) {
      const std::string name = it->first;
      ++it;
      removeVehicle(name);
    } else {
      ++it;
    }
  }
}

const Scene::Vehicle* Scene::vehicle(const std::string& name) const {
  auto it = vehicles_.find(name);
  return it == vehicles_.end() ? nullptr : &it->second;
}

size_t Scene::removeStale(double now) {
  std::vector<std::string> stale;
  for (const auto& [name, v] : vehicles_)
    if (isStale(v, now)) stale.push_back(name);
  for (const std::string& n : stale) removeVehicle(n);
  return stale.size();
}

bool Scene::removeVehicle(const std::string& name) {
  if (!vehicles_.erase(name)) return false;
  log_.removed("vehicle:" + name);
  log_.removed("trail:" + name);
  if (active_ == name) active_ = vehicles_.empty() ? "" : vehicles_.begin()->first;
  return true;
}

void Scene::resetTrails(const std::string& name) {
  for (auto& [n, v] : vehicles_) {
    if (!name.empty() && n != name) continue;
    v.trail.clear();
    v.trail_added = 0;
    v.version = log_.tick();
  }
}

void Scene::setActiveVehicle(const std::string& name) {
  if (!vehicles_.count(name) || active_ == name) return;
  const std::string before = active_;
  active_ = name;
  // Both change color.
  if (auto it = vehicles_.find(before); it != vehicles_.end()) it->second.version = log_.tick();
  vehicles_[name].version = log_.tick();
}

void Scene::cycleActiveVehicle() {
  if (vehicles_.empty()) return;
  auto it = vehicles_.upper_bound(active_);
  setActiveVehicle(it == vehicles_.end() ? vehicles_.begin()->first : it->first);
}

std::string Scene::closestVehicle(double x, double y) const {
  std::string best;
  double best_d = std::numeric_limits<double>::max();
  for (const auto& [name, v] : vehicles_) {
    const double d = std::hypot(v.x - x, v.y - y);
    if (d < best_d) {
      best_d = d;
      best = name;
    }
  }
  return best;
}
