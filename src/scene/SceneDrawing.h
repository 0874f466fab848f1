// The scene as drawing primitives (DrawList.h): which objects are drawn, in which colors and
// sizes, following each object's own hints first, then the kind's GeoAttributes, then the
// defaults written down in docs/scene-and-rendering.md. Time enters for the pulses (they
// grow and fade) and the stale vehicle labels.
#pragma once

#include <optional>
#include <vector>

#include "DrawList.h"
#include "Scene.h"

// Layers, lowest drawn first.
enum DrawLayer {
  kLayerGrid = 0,
  kLayerPolygon = 1,
  kLayerSegList = 2,
  kLayerCircle = 3,
  kLayerPulse = 4,
  kLayerVector = 5,
  kLayerMarker = 6,
  kLayerPoint = 7,
  kLayerTrail = 8,
  kLayerVehicle = 9
};

// Nothing when the object is not drawn (its kind is switched off, or it is over).
std::optional<DrawItem> drawShape(const std::string& id, const GeoShapes::Entry& entry,
                                  const SceneSettings& settings, double now);
std::optional<DrawItem> drawVehicle(const Scene& scene, const Scene::Vehicle& v, double now);
std::optional<DrawItem> drawTrail(const Scene& scene, const Scene::Vehicle& v);
// The vehicle's label in the current name mode ("henry (LOITERING)", "henry (Stale Report:
// 31)"); "" in the "off" mode.
std::string vehicleLabel(const Scene& scene, const Scene::Vehicle& v, double now);
// Every item of the scene.
std::vector<DrawItem> drawScene(const Scene& scene, double now);
// True for items that change with time alone (pulses), which a viewer re-sends every frame.
bool isTimeDependent(const GeoShapes::Entry& entry);
