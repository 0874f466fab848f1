#include "SceneReplay.h"

#include <algorithm>
#include <cctype>

#include "AlogEntry.h"

namespace {

// The value of `key=` in a comma-separated spec (key matched without case), or "".
std::string_view fieldOf(std::string_view spec, std::string_view key) {
  size_t at = 0;
  while (at < spec.size()) {
    while (at < spec.size() && (spec[at] == ' ' || spec[at] == '\t')) ++at;
    const size_t comma = spec.find(',', at);
    const size_t end = comma == std::string_view::npos ? spec.size() : comma;
    std::string_view part = spec.substr(at, end - at);
    if (part.size() > key.size() && part[key.size()] == '=') {
      bool same = true;
      for (size_t i = 0; i < key.size() && same; ++i)
        same = std::tolower(static_cast<unsigned char>(part[i])) == key[i];
      if (same) {
        std::string_view v = part.substr(key.size() + 1);
        while (!v.empty() && (v.back() == ' ' || v.back() == '\t')) v.remove_suffix(1);
        return v;
      }
    }
    if (comma == std::string_view::npos) break;
    at = comma + 1;
  }
  return {};
}

}  // namespace

std::string sceneKeyOf(std::string_view var, std::string_view value) {
  if (var == "NODE_REPORT" || var == "NODE_REPORT_LOCAL") {
    std::string_view name = fieldOf(value, "name");
    return name.empty() ? "" : "v:" + std::string(name);
  }
  if (var == "TRAIL_RESET" || !var.starts_with("VIEW_")) return "";
  const std::string kind = var == "VIEW_GRID_DELTA" || var == "VIEW_GRID_CONFIG"
                               ? std::string("VIEW_GRID")
                               : std::string(var);
  std::string_view label = fieldOf(value, "label");
  if (label.empty()) return kind + ":#";
  if (var == "VIEW_MARKER")
    return kind + ":" + std::string(fieldOf(value, "type")) + "/" + std::string(label);
  return kind + ":" + std::string(label);
}

SceneReplay::SceneReplay(ReplayLogs& logs, Setup setup)
    : logs_(logs), setup_(std::move(setup)), scene_(freshScene()) {}

std::unique_ptr<Scene> SceneReplay::freshScene() const {
  auto s = std::make_unique<Scene>();
  s->settings() = setup_.settings;
  if (setup_.datum) s->setDatum(setup_.datum->first, setup_.datum->second);
  // A replay keeps vehicles it has not heard from for a while, as the field does (warp 1).
  s->setTimeWarp(1);
  if (!setup_.ignore_names.empty()) s->addIgnoreNames(setup_.ignore_names);
  if (!setup_.match_names.empty()) s->addMatchNames(setup_.match_names);
  return s;
}

void SceneReplay::feed(Scene& scene, std::vector<Pick>& picks) {
  std::stable_sort(picks.begin(), picks.end());
  std::string storage;
  AlogEntry e;
  for (const Pick& p : picks) {
    const AlogFileIndex& log = logs_.log(p.log);
    if (!log.entryAt(p.off, storage, e)) continue;
    scene.handleMail(std::string(e.var), std::string(trimmedValue(e)), logs_.name(p.log), p.t);
    ++lines_fed_;
  }
}

void SceneReplay::seek(double t) {
  if (!built_ || t < time_ || t - time_ > kMaxFeedStep) return rebuild(t);
  std::vector<Pick> picks;
  const auto& vars = Scene::variables();
  for (size_t i = 0; i < logs_.size(); ++i) {
    const AlogFileIndex& log = logs_.log(i);
    const double shift = logs_.shift(i);
    for (size_t v = 0; v < vars.size(); ++v) {
      const auto& entries = log.entries(vars[v]);
      size_t& c = cursor_[i][v];
      while (c < entries.size() && entries[c].t + shift <= t) {
        picks.push_back({entries[c].t + shift, i, entries[c].off});
        ++c;
      }
    }
  }
  feed(*scene_, picks);
  time_ = t;
  scene_->update(t);
}

void SceneReplay::rebuild(double t) {
  scene_ = freshScene();
  ++generation_;
  const auto& vars = Scene::variables();
  const size_t trail = static_cast<size_t>(std::max(0, setup_.settings.trails_length)) + 1;
  std::vector<Pick> picks;
  cursor_.assign(logs_.size(), std::vector<size_t>(vars.size(), 0));
  for (size_t i = 0; i < logs_.size(); ++i) {
    const AlogFileIndex& log = logs_.log(i);
    const double shift = logs_.shift(i);
    const double local = t - shift;
    for (size_t v = 0; v < vars.size(); ++v) {
      const std::string& var = vars[v];
      const auto& entries = log.entries(var);
      cursor_[i][v] = countUpTo(entries, local);
      auto pick = [&](uint32_t idx) {
        picks.push_back({entries[idx].t + shift, i, entries[idx].off});
      };
      if (var == "TRAIL_RESET") {
        for (size_t k = 0; k < cursor_[i][v]; ++k) pick(static_cast<uint32_t>(k));
        continue;
      }
      for (const auto& [key, idxs] : log.keys(var)) {
        // Positions of this key's lines up to t (positions follow file order, as times do).
        const size_t n = static_cast<size_t>(
            std::partition_point(idxs.begin(), idxs.end(),
                                 [&](uint32_t k) { return entries[k].t <= local; }) -
            idxs.begin());
        size_t from = 0;
        if (var == "VIEW_GRID_DELTA") {
          // The deltas after the grid's last full posting.
          const auto& grids = log.entries("VIEW_GRID");
          const auto& gkeys = log.keys("VIEW_GRID");
          double full = -1e300;
          if (auto g = gkeys.find(key); g != gkeys.end())
            for (uint32_t k : g->second)
              if (grids[k].t <= local) full = std::max(full, grids[k].t);
          while (from < n && entries[idxs[from]].t < full) ++from;
        } else {
          const size_t keep = var.starts_with("NODE_REPORT") ? trail
                              : key.ends_with(":#")          ? GeoShapes::kMaxUnlabeled
                                                             : 1;
          from = n > keep ? n - keep : 0;
        }
        for (size_t k = from; k < n; ++k) pick(idxs[k]);
      }
    }
  }
  feed(*scene_, picks);
  built_ = true;
  time_ = t;
  scene_->update(t);
}

std::unique_ptr<Scene> SceneReplay::fullReplay(double t) {
  auto scene = freshScene();
  std::vector<Pick> picks;
  for (size_t i = 0; i < logs_.size(); ++i)
    for (const std::string& var : Scene::variables())
      for (const AlogFileIndex::Entry& e : logs_.log(i).entries(var))
        if (e.t + logs_.shift(i) <= t) picks.push_back({e.t + logs_.shift(i), i, e.off});
  feed(*scene, picks);
  scene->update(t);
  return scene;
}
