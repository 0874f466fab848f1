// The scene drawn offscreen with OSMesa (llvmpipe, no display, no GPU): the background (the
// gray of back_shade, or the geo image), the hash marks, the datum, then the scene's drawing
// primitives (SceneDrawing) in layer order. Used for GET /snapshot.png and, later, alogview's
// --png frames. One GL context, made on first use, reused while the object lives; render()
// is not thread-safe (the viewer renders on one thread). Text is not drawn in PNGs (the page
// draws it); docs/scene-and-rendering.md says why.
#pragma once

#include <memory>
#include <vector>

#include "DrawList.h"
#include "GeoImage.h"
#include "Image.h"
#include "Scene.h"
#include "SceneView.h"

class SceneRenderer {
 public:
  SceneRenderer();
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // The image drawn under everything while tiff_viewable is on (nullptr: none).
  void setBackground(std::shared_ptr<const GeoImage> image);
  // Empty when OSMesa could not make a context.
  Image render(const Scene& scene, const SceneView& view, int width, int height, double now);
  Image render(const std::vector<DrawItem>& items, const SceneSettings& settings,
               const SceneView& view, int width, int height);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};
