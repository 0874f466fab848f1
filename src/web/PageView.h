// What a viewer's page shows, so a snapshot can show the same. The page reports its view as
// {"t":"view","cx":..,"cy":..,"mpp":..,"w":..,"h":..} (centre, metres per pixel, its size in
// pixels) whenever the user pans, zooms or resizes it.
#pragma once

#include <optional>

#include "PageMessage.h"
#include "SceneView.h"
#include "WebServer.h"

struct PageView {
  SceneView view;
  int w = 0, h = 0;  // 0: not reported
  // The same area in a width x height picture (the view as reported when the size is not).
  SceneView at(int width, int height) const;
};

// Nothing when a number is missing or mpp is not positive.
std::optional<PageView> pageViewOf(const PageMessage& m);

// GET /snapshot.png?w=W&h=H[&cx=X&cy=Y&mpp=M]: the picture's size (16 to 4096 pixels, 800 x
// 600 when not given) and its view: the one asked for, else the page's, else nothing (the app
// picks one).
struct SnapshotAsk {
  int w = 800, h = 600;
  std::optional<SceneView> view;
};
SnapshotAsk snapshotAsk(const HttpRequest& req, const std::optional<PageView>& page);
