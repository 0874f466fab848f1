// What a page is sent of a scene: one JSON message per frame with the items that changed
// since that page's last message (docs/scene-and-rendering.md has the format):
//   {"t":"scene","full":false,"time":T,"set":{"<id>":{item}},"del":["<id>",...],
//    "app":{"trail:<name>":[x,y,...]}}
// A page's first message, or one after a settings change or an overrun of the removal log,
// is full (every item, and the page drops what it had). Trails are appended point by point
// ("app") instead of re-sent, which keeps 50 vehicles at 4 Hz a few kB/s.
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "Scene.h"

class SceneStream {
 public:
  struct Client {
    bool started = false;
    uint64_t version = 0;
    uint64_t settings_version = 0;
    std::map<std::string, uint64_t> trail_sent;  // vehicle -> trail points it has
  };
  // "" when nothing changed for this client.
  static std::string update(const Scene& scene, double now, Client& client);
};
