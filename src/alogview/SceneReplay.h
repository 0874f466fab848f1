// The scene of a replay at any mission time, fed by the logs through the one scene model
// pMarineViewer feeds from the MOOSDB (src/scene, Scene::handleMail): the same mail, with
// the log's times as the scene's clock.
//
// Stepping forward feeds the lines in between, in time order across the logs. Going back,
// or far forward, rebuilds the scene from nothing, feeding only the lines that decide what it
// shows at that time: per vehicle its last trails_length+1 node reports (of each report
// variable), per shape its last posting (the last 1000 of unlabeled ones, the deltas after a
// grid's last full posting), and every TRAIL_RESET. Feeding everything from the start gives
// the same scene (test_alogview_scene checks it); this way a seek costs the same at the end of
// a 1 GB log as at its start.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "ReplayLogs.h"
#include "Scene.h"

// The key of a scene line: "v:<name>" for a node report, "<VAR>:<label>" for a shape
// ("<VAR>:#" unlabeled, a marker's "<VAR>:<type>/<label>", a grid delta's "VIEW_GRID:<label>"),
// "" for TRAIL_RESET and the variables the scene does not read.
std::string sceneKeyOf(std::string_view var, std::string_view value);

class SceneReplay {
 public:
  // How the scene is set up before any mail (settings, datum, name filters).
  struct Setup {
    SceneSettings settings;
    std::optional<std::pair<double, double>> datum;  // lat, lon
    std::string ignore_names, match_names;
  };
  // A step forward longer than this rebuilds instead of feeding every line in between.
  static constexpr double kMaxFeedStep = 120;

  SceneReplay(ReplayLogs& logs, Setup setup);

  // Brings the scene to mission time `t` (the logs must be indexed that far).
  void seek(double t);
  // Rebuilds at `t`, also when it is the time already shown.
  void rebuild(double t);
  // Feeds everything from the start to `t` into a fresh scene, with no selection: what
  // rebuild() must agree with (tests).
  std::unique_ptr<Scene> fullReplay(double t);

  Scene& scene() { return *scene_; }
  const Scene& scene() const { return *scene_; }
  Setup& setup() { return setup_; }
  double time() const { return time_; }
  // Counts rebuilds: a page that was sent the old scene must be sent the new one whole.
  uint64_t generation() const { return generation_; }
  uint64_t linesFed() const { return lines_fed_; }

 private:
  struct Pick {
    double t;  // mission time
    size_t log;
    uint64_t off;
    bool operator<(const Pick& o) const {
      return t != o.t ? t < o.t : log != o.log ? log < o.log : off < o.off;
    }
  };
  std::unique_ptr<Scene> freshScene() const;
  void feed(Scene& scene, std::vector<Pick>& picks);

  ReplayLogs& logs_;
  Setup setup_;
  std::unique_ptr<Scene> scene_;
  double time_ = 0;
  bool built_ = false;
  uint64_t generation_ = 0;
  uint64_t lines_fed_ = 0;
  // Per log and scene variable: the next entry to feed when stepping forward.
  std::vector<std::vector<size_t>> cursor_;
};
