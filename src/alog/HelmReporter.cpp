#include "HelmReporter.h"

#include <algorithm>
#include <ostream>

#include "AlogEntry.h"
#include "MBUtils.h"
#include "NumberFormat.h"

namespace {

constexpr std::string_view kGreen = "\033[32m";
constexpr std::string_view kBlue = "\033[34m";
constexpr std::string_view kMagenta = "\033[35m";
constexpr std::string_view kReset = "\033[0m";
constexpr std::array<const char*, 5> kGroupLabels = {
    "Active:    ", "Running:   ", "Idle:      ", "Disabled:  ", "Completed: "};
constexpr std::array<const char*, 5> kGroupFields = {"active_bhvs", "running_bhvs", "idle_bhvs",
                                                     "disabled_bhvs", "completed_bhvs"};

// " - - - ... -": the rule before each behavior block; " = = = ... =" before a mode change.
std::string rule(char c) {
  std::string out;
  for (int i = 0; i < 26; ++i) out.append(" ").push_back(c);
  return out;
}

// "a$1$x:b$2$y" -> "a,b": the behavior names of a summary field ("none" is no name).
std::string behaviorNames(const std::string& field) {
  std::string names;
  if (field == "none") return names;
  for (const std::string& item : parseString(field, ':')) {
    const std::string name = item.substr(0, item.find('$'));
    if (name.empty()) continue;
    if (!names.empty()) names.push_back(',');
    names += name;
  }
  return names;
}

bool listHas(const std::string& list, const std::string& name) {
  for (const std::string& item : parseString(list, ',')) {
    if (item == name) return true;
  }
  return false;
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

void HelmReporter::printBehaviors(const AlogEntry& entry, const std::string& iter) {
  os_ << rule('-') << "\n";
  const std::string stamp = std::string(entry.time) + "    (" + iter + ") ";
  for (int g = Active; g < kGroups; ++g) {
    if (g == Completed && groups_[g].empty()) continue;
    // A behavior entering a group is a CHANGE. The original tests its Disabled line with
    // the Idle group (docs/alog-tools.md).
    const int tested = g == Disabled ? Idle : g;
    const bool change = !options_.watch.empty() && listHas(groups_[tested], options_.watch) &&
                        !listHas(printed_[tested], options_.watch);
    if (options_.colors) os_ << (change ? kBlue : kReset);
    os_ << stamp << kGroupLabels[g] << groups_[g];
    if (change) os_ << "             CHANGE";
    // The original resets the color at the end of every line, with --nocolor too.
    os_ << kReset << "\n";
  }
  printed_ = groups_;
}

void HelmReporter::noteSummary(const AlogEntry& entry) {
  std::string iter, modes;
  bool has_modes = false;
  for (const std::string& part : parseStringQ(std::string(trimmedValue(entry)), ',')) {
    const size_t eq = part.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = part.substr(0, eq), val = part.substr(eq + 1);
    if (key == "iter") iter = val;
    if (key == "modes") {
      modes = val;
      has_modes = true;
    }
    for (int g = Active; g < kGroups; ++g) {
      if (key == kGroupFields[g]) groups_[g] = behaviorNames(val);
    }
  }
  if (options_.modes && has_modes && modes != mode_) {
    mode_ = modes;
    // "MODE@ACTIVE:LOITERING": the mode variable's name goes.
    const size_t at = modes.find('@');
    os_ << rule('=') << "\n"
        << entry.time << " Mode: " << (at == std::string::npos ? modes : modes.substr(at + 1))
        << "\n";
  }
  if (options_.behaviors && groups_ != printed_) printBehaviors(entry, iter);
}

void HelmReporter::add(const AlogEntry& entry) {
  const std::string_view var = entry.var;
  if (var == "IVPHELM_LIFE_EVENT") {
    ++life_posts_;
    LifeEvent e;
    const std::string_view value = trimmedValue(entry);
    if (seen_life_.emplace(value).second && parseLifeEvent(value, e)) life_.push_back(e);
  }
  if (options_.life) return;
  if (var == "IVPHELM_SUMMARY") noteSummary(entry);
  if (options_.interleaved.matchesName(var)) {
    std::string_view line = entry.line;
    if (options_.truncate) line = line.substr(0, 80);
    os_ << line << "\n";
  }
}

void HelmReporter::printLifeTable() {
  const std::string stars = "      " + std::string(51, '*');
  const std::string title = "      *        Summary of Behavior Life Events          *";
  for (const std::string& line : {stars, title, stars}) {
    if (options_.colors) os_ << kMagenta;
    os_ << line;
    if (options_.colors) os_ << kReset;
    os_ << "\n";
  }
  os_ << "\n";
  std::vector<std::array<std::string, 6>> rows = {
      {"Time", "Iter", "Event", "Behavior", "Behavior Type", "Spawning Seed"}};
  for (const auto& e : life_) rows.push_back({e.time, e.iter, e.event, e.behavior, e.type, e.seed});
  std::array<size_t, 6> width{};
  for (const auto& r : rows) {
    for (size_t c = 0; c < r.size(); ++c) width[c] = std::max(width[c], r[c].size());
  }
  // Cells padded to their column, two blanks after each; the iteration is right-aligned.
  auto cells = [&](const std::array<std::string, 6>& r, bool header) {
    std::string line;
    for (size_t c = 0; c < r.size(); ++c) {
      const std::string pad(width[c] - r[c].size(), ' ');
      line += c == 1 && !header ? pad + r[c] : r[c] + pad;
      line += "  ";
    }
    return line;
  };
  os_ << cells(rows[0], true) << "\n";
  std::string dashes;
  for (size_t c = 0; c < width.size(); ++c) {
    dashes += std::string(width[c] + (c + 1 == width.size() ? 2 : 0), '-');
    if (c + 1 < width.size()) dashes += "  ";
  }
  os_ << dashes << "\n";
  for (size_t i = 1; i < rows.size(); ++i) {
    const bool spawn = life_[i - 1].event == "spawn";
    if (options_.colors && spawn) os_ << kGreen;
    os_ << cells(rows[i], false);
    if (options_.colors && spawn) os_ << kReset;
    os_ << "\n";
  }
}

void HelmReporter::finish(uint64_t total_lines) {
  const std::string total = withCommas(total_lines);
  if (!options_.life) {
    os_ << "\n" << total << " lines total.\n\n\n\n";
    return;
  }
  os_ << total << " lines total.\n" << life_posts_ << " life events.\n\n\n\n";
  printLifeTable();
}
