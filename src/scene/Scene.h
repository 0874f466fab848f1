// One scene model: what a viewer draws, in local coordinates. It is fed MOOS mail, live
// (pMarineViewer) or read back from an .alog, and drawn by the browser page and by the
// OSMesa renderer alike (docs/scene-and-rendering.md).
//
// Vehicles come from NODE_REPORT / NODE_REPORT_LOCAL (src/nodereport's format): local X/Y
// when the report has them, else LAT/LON through the datum. Each keeps its latest report,
// the time it arrived and a trail of its last `trails_length` positions. A vehicle not heard
// from for stale_report_thresh seconds is stale (its label says so); in a simulation (time
// warp > 1) it is removed stale_remove_thresh seconds later, while in the field (warp 1) it
// stays until removeStale() (guide 46.9.2). TRAIL_RESET = <name> clears that vehicle's trail
// (any other value clears every trail).
//
// The VIEW_* shapes live in GeoShapes. ignore_name / match_name (46.12) filter vehicles by
// name and shapes by the community that sent them.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ChangeLog.h"
#include "GeoShapes.h"
#include "MOOSGeodesy.h"
#include "NodeRecord.h"
#include "SceneSettings.h"

class Scene {
 public:
  struct Vehicle {
    NodeRecord record;
    double x = 0, y = 0;
    double received = 0;  // scene time of the latest report
    std::deque<std::pair<double, double>> trail;
    uint64_t trail_added = 0;  // points ever added since the last reset
    uint64_t version = 0;
  };
  enum class Mail { Used, NotMine, Bad, Filtered };

  Scene() : shapes_(log_) {}
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  SceneSettings& settings() { return settings_; }
  const SceneSettings& settings() const { return settings_; }
  // The datum for reports with LAT/LON only (the mission's LatOrigin/LongOrigin).
  bool setDatum(double lat, double lon) { return geodesy_.Initialise(lat, lon); }
  const CMOOSGeodesy& geodesy() const { return geodesy_; }
  void setTimeWarp(double warp) { warp_ = warp; }
  // Comma-separated names (46.12): a name passes if it matches one of `match` (when any)
  // and none of `ignore`.
  void addIgnoreNames(const std::string& names);
  void addMatchNames(const std::string& names);
  bool namePasses(const std::string& name) const;

  // Variables the scene reads.
  static const std::vector<std::string>& variables();
  // One piece of mail. `community` is the sender's, for the name filter.
  Mail handleMail(const std::string& var, const std::string& value, const std::string& community,
                  double now);
  Mail handleNodeReport(const std::string& report, double now);
  // Expires shapes and removes the stale vehicles of a simulation; call once per frame.
  void update(double now);

  const std::map<std::string, Vehicle>& vehicles() const { return vehicles_; }
  const Vehicle* vehicle(const std::string& name) const;
  bool isStale(const Vehicle& v, double now) const {
    return now - v.received > settings_.stale_report_thresh;
  }
  // Removes every stale vehicle (alt+k) and returns how many.
  size_t removeStale(double now);
  bool removeVehicle(const std::string& name);
  void resetTrails(const std::string& name = "");

  // The active vehicle (red, shown in the data fields): the first heard, until changed.
  const std::string& activeVehicle() const { return active_; }
  void setActiveVehicle(const std::string& name);
  void cycleActiveVehicle();  // 'v'
  // The vehicle nearest a point ("" when none), for the $[VNAME_CLOSEST] macros.
  std::string closestVehicle(double x, double y) const;

  GeoShapes& shapes() { return shapes_; }
  const GeoShapes& shapes() const { return shapes_; }
  ChangeLog& changes() { return log_; }
  const ChangeLog& changes() const { return log_; }
  // Bumped whenever the settings change how everything is drawn (the page redraws all).
  uint64_t settingsVersion() const { return settings_version_; }
  void settingsChanged() { settings_version_ = log_.tick(); }
  double lastTime() const { return last_time_; }

  // Local position of a lat/lon through the datum.
  std::optional<std::pair<double, double>> toLocal(double lat, double lon) const;

 private:
  ChangeLog log_;
  SceneSettings settings_;
  GeoShapes shapes_;
  CMOOSGeodesy geodesy_;
  double warp_ = 1;
  std::vector<std::string> ignore_, match_;
  std::map<std::string, Vehicle> vehicles_;
  std::string active_;
  uint64_t settings_version_ = 0;
  double last_time_ = 0;
};
