// A view onto a scene: the local point at the centre and the scale (metres per pixel). The
// page keeps its own while the user pans and zooms and reports it to the viewer, so a
// snapshot shows what the page shows; without one, a view fits what there is to see.
#pragma once

#include <optional>

#include "Scene.h"

struct SceneView {
  double cx = 0, cy = 0;
  double mpp = 0.5;  // metres per pixel
};

struct SceneBounds {
  double x_min, x_max, y_min, y_max;
};
// The extent of the vehicles, their trails and the shapes; nothing for an empty scene.
std::optional<SceneBounds> sceneBounds(const Scene& scene);
// The view that shows `b` in a width x height picture with a margin (defaults to a 200 m
// square around the datum when there is nothing).
SceneView fitView(const std::optional<SceneBounds>& b, int width, int height);
