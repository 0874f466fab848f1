// alogview (users guide ch. 87-88) over the browser: the replay of one or more logs served as
// pMarineViewer's page (src/web/assets/viewer.js, the same map) with alogview.js on top: a
// time slider, play/pause and speed, the helm pane (mode, behaviors by state, warnings,
// errors, mode history, life events), the IvP functions the helm posted, variable histories
// and two log plots. It also renders frames with OSMesa (--png, --timelapse).
//
// One thread owns the replay: tick() takes the page messages the server thread queued,
// moves the replay clock when playing, indexes a little more of the logs, and sends each
// page what changed. HTTP requests (snapshots, state) take the same lock.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "AlogViewOptions.h"
#include "GeoImage.h"
#include "HelmTimeline.h"
#include "IpfTimeline.h"
#include "PageInbox.h"
#include "PageMessage.h"
#include "PageView.h"
#include "ReplayLogs.h"
#include "SceneRenderer.h"
#include "SceneReplay.h"
#include "SceneStream.h"
#include "SceneView.h"
#include "VariableHistory.h"
#include "WebServer.h"

class AlogView {
 public:
  static constexpr double kMinWarp = 0.125, kMaxWarp = 64;

  explicit AlogView(AlogViewOptions options);
  ~AlogView();

  // Opens the logs (their first lines), reads REGION_INFO, loads the background images.
  // Notes on what was found go to `log` (the original prints its image search too).
  bool open(std::string& why, std::ostream& log);

  // --png: the frame at mission time `t`.
  bool renderPng(const std::string& path, double t, std::string& why);
  // --timelapse: one PNG per `step` seconds, the same view for all (fitting the whole run).
  bool renderTimelapse(const std::string& dir, double step, std::string& why, std::ostream& log);
  // The picture at `t` (the view fits the scene, or the background image, as the page).
  Image frame(double t, int width, int height, std::optional<SceneView> view = std::nullopt);

  bool serve(std::string& why);
  int port() const { return server_ ? server_->port() : 0; }
  // One step of the replay loop; `real_now` in seconds of any steady clock.
  void tick(double real_now);
  void stop();

  HttpResponse serveHttp(const HttpRequest& req);
  void handlePageMessage(uint64_t client, const PageMessage& m);

  // The replay's state, for tests and the app.
  double time() const { return time_; }
  bool playing() const { return playing_; }
  double warp() const { return warp_; }
  double startTime() const;
  double endTime() const;
  void seek(double t);
  ReplayLogs& logs() { return logs_; }
  SceneReplay& replay() { return *replay_; }
  // The page's messages about log `node` as they would be sent now.
  std::string helmJson(const std::string& node);
  std::string ipfJson(const std::string& node);
  std::string varsJson(const std::vector<std::pair<std::string, std::string>>& vars);
  std::string plotJson(int side, const std::string& node, const std::string& var);
  std::string replayJson(bool with_nodes) const;

 private:
  struct Pane {
    std::string helm_node, ipf_node;
    std::vector<std::pair<std::string, std::string>> vars;  // node, variable
    std::string plot[2][2];                                 // side: node, variable
    bool plot_changed[2] = {true, true};
  };
  struct Client {
    SceneStream::Client stream;
    uint64_t generation = 0;
    Pane pane;
    double sent_time = -1e300;  // replay time of the panes last sent
    double sent_real = -1e300;  // when they were sent
    bool pane_changed = true;
    long ipf_iteration = -2;
  };

  std::optional<size_t> logOf(const std::string& node) const;
  std::string helloJson() const;
  std::string settingsJson() const;
  std::string statusJson() const;
  const std::vector<AlogFileIndex::Entry>& historyOf(size_t log, const std::string& var);
  SceneView viewFor(const Scene& scene, int width, int height) const;
  void sendUpdates(double real_now);
  void setTime(double t);

  AlogViewOptions opt_;
  ReplayLogs logs_;
  std::unique_ptr<SceneReplay> replay_;
  std::vector<std::unique_ptr<HelmTimeline>> helms_;
  std::vector<std::unique_ptr<IpfTimeline>> ipfs_;
  std::map<std::pair<size_t, std::string>, std::vector<AlogFileIndex::Entry>> histories_;
  std::shared_ptr<GeoImage> image_;
  std::string image_png_;
  SceneRenderer renderer_;
  std::optional<double> region_zoom_, region_pan_x_, region_pan_y_;

  mutable std::mutex mutex_;
  PageInbox inbox_;  // before server_: it outlives the server thread that fills it
  std::unique_ptr<WebServer> server_;
  std::map<uint64_t, Client> clients_;
  std::optional<PageView> page_view_;

  double time_ = 0;
  bool playing_ = false;
  double warp_ = 1;
  double last_real_ = -1;
  double last_status_ = -1e300;
  double last_nodes_ = -1e300;
  double actual_warp_ = 0;
  double measured_since_ = -1, measured_from_time_ = 0;
};
