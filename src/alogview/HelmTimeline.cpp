#include "HelmTimeline.h"

#include <algorithm>

const std::vector<std::string>& HelmTimeline::variables() {
  static const std::vector<std::string> v = {
      "IVPHELM_SUMMARY",    "IVPHELM_STATE", "IVPHELM_DOMAIN", "IVPHELM_MODESET",
      "IVPHELM_LIFE_EVENT", "BHV_WARNING",   "BHV_ERROR",      "BHV_IPF"};
  return v;
}

bool HelmTimeline::hasHelm() const {
  return !log_.entries("IVPHELM_SUMMARY").empty() || !log_.entries("IVPHELM_STATE").empty();
}

std::string HelmTimeline::valueAt(uint64_t off) const {
  std::string storage;
  AlogEntry e;
  if (!log_.entryAt(off, storage, e)) return "";
  return std::string(trimmedValue(e));
}

std::string HelmTimeline::latest(const std::string& var, double t) const {
  const auto& entries = log_.entries(var);
  const size_t n = countUpTo(entries, t);
  return n == 0 ? "" : valueAt(entries[n - 1].off);
}

void HelmTimeline::extendSnapshots(size_t upto) {
  const auto& entries = log_.entries("IVPHELM_SUMMARY");
  upto = std::min(upto, entries.size());
  if (snapshots_.empty()) snapshots_.push_back(building_);
  std::string last_modes = building_.field("modes");
  while (applied_ < upto) {
    building_.apply(valueAt(entries[applied_].off));
    if (building_.field("modes") != last_modes) {
      last_modes = building_.field("modes");
      mode_changes_.push_back({entries[applied_].t, last_modes});
    }
    ++applied_;
    if (applied_ % kSnapshotEvery == 0) snapshots_.push_back(building_);
  }
}

HelmTimeline::State HelmTimeline::stateAt(double t) {
  State s;
  const auto& entries = log_.entries("IVPHELM_SUMMARY");
  const size_t n = countUpTo(entries, t);
  extendSnapshots(n);
  const size_t k = std::min(n / kSnapshotEvery, snapshots_.size() - 1);
  s.summary = snapshots_[k];
  for (size_t i = k * kSnapshotEvery; i < n; ++i) s.summary.apply(valueAt(entries[i].off));
  if (n > 0) s.summary_time = entries[n - 1].t;
  s.helm_state = latest("IVPHELM_STATE", t);
  s.domain = latest("IVPHELM_DOMAIN", t);
  s.modeset = latest("IVPHELM_MODESET", t);
  return s;
}

std::vector<HelmTimeline::Event> HelmTimeline::recent(const std::string& var, double t, size_t max,
                                                      size_t* upto, size_t* total) const {
  const auto& entries = log_.entries(var);
  const size_t n = countUpTo(entries, t);
  if (upto) *upto = n;
  if (total) *total = entries.size();
  std::vector<Event> out;
  for (size_t i = n; i > 0 && out.size() < max; --i)
    out.push_back({entries[i - 1].t, valueAt(entries[i - 1].off)});
  return out;
}

std::vector<HelmTimeline::Event> HelmTimeline::modeHistory(double t, size_t max) {
  extendSnapshots(countUpTo(log_.entries("IVPHELM_SUMMARY"), t));
  std::vector<Event> out;
  for (auto it = mode_changes_.rbegin(); it != mode_changes_.rend() && out.size() < max; ++it)
    if (it->t <= t) out.push_back(*it);
  return out;
}
