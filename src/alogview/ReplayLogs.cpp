#include "ReplayLogs.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "HelmTimeline.h"
#include "Scene.h"
#include "SceneReplay.h"

std::vector<std::string> ReplayLogs::trackedVariables() {
  std::vector<std::string> v = Scene::variables();
  for (const std::string& h : HelmTimeline::variables()) v.push_back(h);
  v.push_back("REGION_INFO");
  return v;
}

bool ReplayLogs::open(const std::vector<std::string>& paths, std::string& why) {
  for (const std::string& p : paths) {
    auto log = std::make_unique<AlogFileIndex>(trackedVariables(), sceneKeyOf);
    if (!log->open(p, why)) return false;
    logs_.push_back(std::move(log));
  }
  double earliest = std::numeric_limits<double>::infinity();
  for (const auto& l : logs_)
    if (l->logStart()) earliest = std::min(earliest, *l->logStart());
  for (const auto& l : logs_)
    shifts_.push_back(l->logStart() && std::isfinite(earliest) ? *l->logStart() - earliest : 0);
  return !logs_.empty();
}

std::string ReplayLogs::name(size_t i) const {
  if (!logs_[i]->node().empty()) return logs_[i]->node();
  std::string stem = std::filesystem::path(logs_[i]->path()).filename().string();
  for (const char* ext : {".gz", ".alog"})
    if (stem.size() > std::string(ext).size() && stem.ends_with(ext))
      stem.resize(stem.size() - std::string(ext).size());
  return stem;
}

double ReplayLogs::startTime() const {
  double t = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < logs_.size(); ++i) t = std::min(t, logs_[i]->firstTime() + shifts_[i]);
  return std::isfinite(t) ? t : 0;
}

double ReplayLogs::endTime() const {
  double t = startTime();
  for (size_t i = 0; i < logs_.size(); ++i)
    if (std::isfinite(logs_[i]->lastTime())) t = std::max(t, logs_[i]->lastTime() + shifts_[i]);
  return t;
}

bool ReplayLogs::indexSome() {
  AlogFileIndex* least = nullptr;
  double least_t = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < logs_.size(); ++i) {
    if (logs_[i]->complete()) continue;
    const double t = logs_[i]->indexedTime() + shifts_[i];
    if (!least || t < least_t) least = logs_[i].get(), least_t = t;
  }
  if (!least) return false;
  least->indexSome();
  return true;
}

void ReplayLogs::indexUntil(double mission_time) {
  for (size_t i = 0; i < logs_.size(); ++i) logs_[i]->indexUntil(mission_time - shifts_[i]);
}

bool ReplayLogs::complete() const {
  return std::all_of(logs_.begin(), logs_.end(), [](const auto& l) { return l->complete(); });
}

double ReplayLogs::progress() const {
  double sum = 0;
  for (const auto& l : logs_) sum += l->progress();
  return logs_.empty() ? 1 : sum / double(logs_.size());
}

double ReplayLogs::indexedTime() const {
  double t = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < logs_.size(); ++i)
    if (!logs_[i]->complete()) t = std::min(t, logs_[i]->indexedTime() + shifts_[i]);
  return t;
}
