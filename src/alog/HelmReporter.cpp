#include "HelmReporter.h"

#include <algorithm>
#include <ostream>

#include "AlogEntry.h"
#include "MBUtils.h"
#include "NumberFormat.h"

namespace {

constexpr std::string_view kGreen = "\033[32m";
constexpr std::string_view kReset = "\033[0m";
const std::string kModeRule(50, '=');
const std::string kBhvRule(50, '-');
constexpr std::array<const char*, 4> kGroupNames = {"Active:", "Running:", "Idle:", "Completed:"};

bool listHas(const std::string& list, const std::string& name) {
  for (const std::string& item : parseString(list, ',')) {
    if (item == name) return true;
  }
  return false;
}

std::string field(const std::string& value, const std::string& key) {
  std::string out;
  tokParse(value, key, ',', '=', out);
  return stripBlankEnds(out);
}

}  // namespace

bool parseLifeEvent(std::string_view value, LifeEvent& e) {
  e = LifeEvent{};
  // Fields are "key=value" joined by ','; the seed may itself hold '=' and '#'. The helm
  // writes "iter" twice (before and after spawning); the later one is the spawn iteration.
  for (const std::string& raw : parseString(std::string(value), ',')) {
    const std::string part = stripBlankEnds(raw);
    const size_t eq = part.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = part.substr(0, eq), val = stripBlankEnds(part.substr(eq + 1));
    if (key == "time") e.time = val;
    if (key == "iter") e.iter = val;
    if (key == "event") e.event = val;
    if (key == "bname") e.behavior = val;
    if (key == "btype") e.type = val;
    if (key == "seed") e.seed = val;
  }
  return !e.event.empty() && !e.behavior.empty();
}

HelmReporter::HelmReporter(HelmReportOptions options, std::ostream& os)
    : options_(std::move(options)), os_(os) {}

void HelmReporter::printInterleaved(const AlogEntry& entry) {
  flushBehaviors();
  os_ << doubleToString(entry.timestamp, 3) << "      " << entry.var << "      " << entry.src << " "
      << trimmedValue(entry) << "\n";
}

void HelmReporter::noteMode(double time, const std::string& mode) {
  if (mode == mode_) return;
  flushBehaviors();
  mode_ = mode;
  os_ << kModeRule << "\n" << doubleToString(time, 3) << " Mode: " << mode << "\n";
}

void HelmReporter::flushBehaviors() {
  if (!pending_) return;
  pending_ = false;
  if (groups_ == printed_) return;
  os_ << kBhvRule << "\n";
  const std::string stamp = doubleToString(pending_time_, 3) + " (" + iteration_ + ") ";
  for (size_t g = 0; g < groups_.size(); ++g) {
    if (g == Completed && groups_[g].empty()) continue;
    os_ << stamp << kGroupNames[g];
    if (!groups_[g].empty()) os_ << " " << groups_[g];
    if (!options_.watch.empty() && listHas(groups_[g], options_.watch) &&
        !listHas(printed_[g], options_.watch)) {
      os_ << " CHANGE";
    }
    os_ << "\n";
  }
  printed_ = groups_;
}

void HelmReporter::add(const AlogEntry& entry) {
  const std::string_view var = entry.var;
  if (var == "IVPHELM_LIFE_EVENT") {
    LifeEvent e;
    const std::string_view value = trimmedValue(entry);
    if (seen_life_.emplace(value).second && parseLifeEvent(value, e)) {
      if (iteration_.empty()) iteration_ = e.iter;
      life_.push_back(std::move(e));
    }
    return;
  }
  if (options_.report == HelmReport::Life) return;
  // Iteration posts come once per helm iteration, so older ones are re-sent copies;
  // everything else reported is rare enough to remember line by line.
  const bool iteration_var = var == "IVPHELM_ITER" || var == "IVPHELM_SUMMARY";
  if (iteration_var) {
    if (entry.timestamp < latest_iteration_time_) return;
    latest_iteration_time_ = entry.timestamp;
  } else if (!seen_lines_.emplace(entry.line).second) {
    return;
  }
  if (var == "IVPHELM_ITER") {
    // A new helm iteration closes the previous one's behavior changes.
    const std::string iter(trimmedValue(entry));
    double n = 0;
    const std::string text =
        setDoubleOnString(n, iter) ? std::to_string(static_cast<long long>(n)) : iter;
    if (text != iteration_) flushBehaviors();
    iteration_ = text;
  } else if (var == "IVPHELM_MODE") {
    noteMode(entry.timestamp, std::string(trimmedValue(entry)));
  } else if (var == "IVPHELM_SUMMARY") {
    const std::string value(trimmedValue(entry));
    const std::string iter = field(value, "iter");
    if (!iter.empty() && iter != iteration_) {
      flushBehaviors();
      iteration_ = iter;
    }
    const std::string modes = field(value, "modes");
    if (!modes.empty()) noteMode(entry.timestamp, modes);
  } else if (options_.report == HelmReport::Behaviors && var.substr(0, 12) == "IVPHELM_BHV_") {
    const std::string_view group = var.substr(12);
    int g = -1;
    if (group == "ACTIVE") g = Active;
    if (group == "RUNNING") g = Running;
    if (group == "IDLE") g = Idle;
    if (group == "COMPLETED") g = Completed;
    if (g < 0) return;
    groups_[g] = std::string(trimmedValue(entry));
    if (!pending_) pending_time_ = entry.timestamp;
    pending_ = true;
  }
  if (options_.interleaved.matchesName(var)) printInterleaved(entry);
}

void HelmReporter::finish(uint64_t total_lines) {
  flushBehaviors();
  if (options_.report != HelmReport::Life) {
    os_ << withCommas(total_lines) << " lines total.\n";
    return;
  }
  os_ << withCommas(total_lines) << " lines total.\n" << life_.size() << " life events.\n";
  const std::string stars(47, '*');
  os_ << stars << "\n*      Summary of Behavior Life Events        *\n" << stars << "\n";
  std::vector<std::array<std::string, 6>> rows = {
      {"Time", "Iter", "Event", "Behavior", "Behavior Type", "Spawning Seed"},
      {"----", "----", "-----", "--------", "-------------", "-------------"}};
  for (const auto& e : life_) rows.push_back({e.time, e.iter, e.event, e.behavior, e.type, e.seed});
  std::array<size_t, 6> width{};
  for (const auto& r : rows) {
    for (size_t c = 0; c < r.size(); ++c) width[c] = std::max(width[c], r[c].size());
  }
  for (size_t i = 0; i < rows.size(); ++i) {
    const bool spawn = i >= 2 && life_[i - 2].event == "spawn";
    if (options_.colors && spawn) os_ << kGreen;
    std::string line;
    for (size_t c = 0; c < rows[i].size(); ++c) {
      line += rows[i][c];
      if (c + 1 < rows[i].size()) line += std::string(width[c] - rows[i][c].size() + 2, ' ');
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    os_ << line;
    if (options_.colors && spawn) os_ << kReset;
    os_ << "\n";
  }
}
