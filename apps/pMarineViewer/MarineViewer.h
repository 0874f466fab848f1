// pMarineViewer (users guide ch. 45-46) as a browser app: the scene (src/scene) fed by the
// mail, served live on http://127.0.0.1:<http_port>/ (src/web) and as OSMesa snapshots
// (src/render). Posting happens on the app thread: the page's clicks and buttons queue
// requests that Iterate() carries out. With no page open, Iterate() only expires shapes and
// stale vehicles and answers appcast requests, so a headless viewer costs little.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "AppCastTree.h"
#include "AppCastingMOOSApp.h"
#include "GeoImage.h"
#include "PageInbox.h"
#include "PageMessage.h"
#include "PageView.h"
#include "RealmPane.h"
#include "Scene.h"
#include "SceneRenderer.h"
#include "SceneStream.h"
#include "SceneView.h"
#include "ScopeSettings.h"
#include "ViewerCommands.h"
#include "ViewerRequests.h"
#include "WebServer.h"

class MarineViewer : public AppCastingMOOSApp {
 public:
  MarineViewer();
  ~MarineViewer() override;

  void PrintHelp(std::ostream& out) const override;
  // The port the page is served on (0 before start-up or without a server).
  int httpPort() const { return server_ ? server_->port() : 0; }
  // For unit tests: what a page message does, and the posts it led to.
  void handlePageMessage(uint64_t client, const PageMessage& m);
  // The scene, for tests (the app thread owns it).
  const Scene& scene() const { return scene_; }
  // Serves one HTTP request as the server thread would.
  HttpResponse serveHttp(const HttpRequest& req);

 protected:
  bool OnStartUp() override;
  bool OnConnectToServer() override;
  bool OnNewMail(MOOSMSG_LIST& mail) override;
  bool Iterate() override;
  bool buildReport() override;
  void OnQuit() override;

 private:
  void declareParams();
  void registerVariables();
  void post(const std::vector<Poke>& pokes, uint64_t client);
  void loadImages();
  void postRegionInfo();
  void sendToClients();
  std::string helloJson() const;
  std::string settingsJson() const;
  std::string statusJson(double now) const;
  std::string appcastJson() const;
  // The realmcast pane is shown (and its requests renewed) in the realmcast content mode,
  // with the panes viewable, a page open and the refresh mode not paused.
  bool realmShown() const;
  std::vector<std::string> vehicleNames() const;

  PageInbox inbox_;
  // Guarded by mutex_: the scene and what the server thread reads.
  mutable std::mutex mutex_;
  Scene scene_;
  std::map<uint64_t, SceneStream::Client> clients_;
  std::optional<PageView> page_view_;
  std::shared_ptr<GeoImage> image_;
  std::string image_png_;
  SceneRenderer renderer_;

  // Configuration.
  std::string http_bind_ = "127.0.0.1";
  int http_port_ = 9080;
  ViewerButtons buttons_;
  ViewerActions actions_;
  ClickContexts contexts_;
  Commander commander_;
  std::vector<std::string> scope_vars_;
  std::string content_mode_ = "appcast";
  std::string refresh_mode_ = "events";
  bool infocast_viewable_ = true;
  double infocast_width_ = 30, infocast_height_ = 75;
  std::string appcast_color_scheme_ = "indigo", realmcast_color_scheme_ = "hillside";
  std::map<std::string, std::string> ui_settings_;  // accepted page-look settings, by name
  // Guarded by mutex_ (/state.json reads it): realmcasts, watchcasts, the pane's choices.
  RealmPane realm_{"pmv"};
  double last_realm_sent_ = 0;
  bool log_the_image_ = false;
  bool node_report_unc_ = false;
  std::vector<std::string> image_notes_;

  // Run state (app thread).
  std::unique_ptr<WebServer> server_;
  AppCastTree tree_;
  std::unique_ptr<ViewerRequests> requests_;
  std::string sel_node_, sel_app_;
  bool appcast_changed_ = true;
  double last_appcast_sent_ = 0;
  double last_status_sent_ = 0;
  std::string scope_var_;
  std::map<std::string, std::pair<double, std::string>> scope_values_;  // var -> (time, value)
  size_t vehicles_seen_ = 0;
  unsigned long posts_made_ = 0;
  unsigned long unhandled_ = 0;
  std::string last_post_;
};
