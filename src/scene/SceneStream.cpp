#include "SceneStream.h"

#include <vector>

#include "SceneDrawing.h"

namespace {

struct Message {
  std::string set, del, app;
  void addSet(const DrawItem& item) {
    if (!set.empty()) set += ',';
    appendJsonString(set, item.id);
    set += ':';
    appendJson(set, item);
  }
  void addDel(const std::string& id) {
    if (!del.empty()) del += ',';
    appendJsonString(del, id);
  }
};

}  // namespace

std::string SceneStream::update(const Scene& scene, double now, Client& client) {
  const ChangeLog& log = scene.changes();
  std::vector<std::string> removed;
  const bool full = !client.started || client.settings_version != scene.settingsVersion() ||
                    !log.removedSince(client.version, removed);
  Message m;
  for (const auto& [id, e] : scene.shapes().entries()) {
    const bool timed = isTimeDependent(e);
    if (!full && !timed && e.version <= client.version) continue;
    if (auto item = drawShape(id, e, scene.settings(), now))
      m.addSet(*item);
    else if (!full)
      m.addDel(id);  // switched off, or a pulse that is over
  }
  for (const auto& [name, v] : scene.vehicles()) {
    if (full || v.version > client.version || scene.isStale(v, now)) {
      if (auto item = drawVehicle(scene, v, now)) m.addSet(*item);
    }
    // A vehicle new to this page gets its whole trail item; later points are appended.
    const bool known = client.trail_sent.count(name) > 0;
    uint64_t& sent = client.trail_sent[name];
    if (full || !known || v.trail_added < sent) {
      if (auto item = drawTrail(scene, v)) m.addSet(*item);
    } else if (v.trail_added > sent && scene.settings().trails_viewable) {
      const size_t n = std::min<uint64_t>(v.trail_added - sent, v.trail.size());
      std::string pts;
      for (size_t i = v.trail.size() - n; i < v.trail.size(); ++i) {
        if (!pts.empty()) pts += ',';
        appendJsonNumber(pts, v.trail[i].first);
        pts += ',';
        appendJsonNumber(pts, v.trail[i].second);
      }
      if (!m.app.empty()) m.app += ',';
      appendJsonString(m.app, "trail:" + name);
      m.app += ":[" + pts + "]";
    }
    sent = v.trail_added;
  }
  if (!full)
    for (const std::string& id : removed) m.addDel(id);
  for (auto it = client.trail_sent.begin(); it != client.trail_sent.end();)
    it = scene.vehicle(it->first) ? std::next(it) : client.trail_sent.erase(it);

  client.started = true;
  client.version = log.current();
  client.settings_version = scene.settingsVersion();
  if (!full && m.set.empty() && m.del.empty() && m.app.empty()) return "";
  std::string out = "{\"t\":\"scene\",\"full\":";
  out += full ? "true" : "false";
  out += ",\"time\":";
  appendJsonNumber(out, now);
  out += ",\"set\":{" + m.set + "},\"del\":[" + m.del + "],\"app\":{" + m.app + "}}";
  return out;
}
