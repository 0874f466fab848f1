#include "AlogSplitter.h"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <memory>
#include <ostream>
#include <vector>

#include "AlogReader.h"
#include "KlogFileCache.h"
#include "MBUtils.h"
#include "ToolCommandLine.h"

namespace {

struct VarSummary {
  uint64_t lines = 0;
  double start = 0;
  double stop = 0;
  bool numeric = true;
  std::vector<std::string> sources;
};

// File names must not contain '/', which MOOS variable names may.
std::string klogName(std::string_view stem) {
  std::string name(stem);
  std::replace(name.begin(), name.end(), '/', '_');
  return name + ".klog";
}

// The value's fields as comma-separated key=value pairs.
std::vector<std::pair<std::string, std::string>> csPairs(const std::string& value) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const std::string& part : parseString(value, ',')) {
    const size_t eq = part.find('=');
    if (eq == std::string::npos) continue;
    out.emplace_back(stripBlankEnds(part.substr(0, eq)), stripBlankEnds(part.substr(eq + 1)));
  }
  return out;
}

// The variables the original gives an open file first (its --verbose says "VIP Caching"):
// what a viewer plots first.
bool isVipVariable(std::string_view var) {
  for (std::string_view vip :
       {"NAV_X", "NAV_Y", "NAV_HEADING", "NAV_HEADING_OVER_GROUND", "NAV_LAT", "NAV_LONG",
        "NAV_SPEED", "DESIRED_RUDDER", "DESIRED_THRUST"}) {
    if (var == vip) return true;
  }
  return false;
}

}  // namespace

bool addDetachedSpec(const std::string& spec, SplitOptions& options) {
  std::vector<std::string> parts = parseString(spec, ':');
  if (parts.empty() || stripBlankEnds(parts[0]).empty()) return false;
  auto& keys = options.detached[stripBlankEnds(parts[0])];
  for (size_t i = 1; i < parts.size(); ++i) keys.insert(stripBlankEnds(parts[i]));
  return true;
}

std::string defaultSplitDir(const std::string& alog_path) {
  return alogStem(alog_path) + "_alvtmp";
}

bool AlogSplitter::run(AlogReader& reader, std::string& error, std::ostream* verbose) {
  if (::mkdir(options_.dir.c_str(), 0755) != 0) {
    error = "cannot create " + options_.dir + ": " + std::strerror(errno);
    return false;
  }
  std::map<std::string, VarSummary> summary;
  KlogFileCache files(options_.dir, options_.max_open_files, {});
  std::string line;
  double start = 0, stop = 0;
  bool any = false;
  // The original keeps a file open for the first variables (--max_fptrs of them and one
  // more, the VIP ones beyond that) and splits the others in later passes; --verbose tells
  // which.
  size_t cached = 0;
  bool cache_exceeded = false;

  AlogEntry entry;
  while (reader.nextEntry(entry)) {
    if (hasNegativeTime(entry)) continue;
    start = any ? std::min(start, entry.timestamp) : entry.timestamp;
    stop = any ? std::max(stop, entry.timestamp) : entry.timestamp;
    any = true;
    std::string stem(entry.var);
    // The original gathers every VIEW_* drawing in one file, as a viewer draws them.
    if (entry.var.starts_with("VIEW_")) stem = "VISUALS";
    if (entry.var == "BHV_IPF") {
      // One IvP function file per behavior: the behavior is the source's last part.
      const size_t colon = entry.src.rfind(':');
      if (colon != std::string_view::npos) stem += "_" + std::string(entry.src.substr(colon + 1));
    }
    VarSummary& s = summary[stem];
    if (s.lines == 0) {
      s.start = s.stop = entry.timestamp;
      const bool vip = isVipVariable(stem);
      if (cached <= options_.max_open_files || vip) {
        ++cached;
        if (verbose) {
          *verbose << (vip ? "VIP Caching: " : "Caching: ") << stem << " (" << cached << ")"
                   << options_.max_open_files << "\n";
        }
      } else {
        cache_exceeded = true;
      }
    }
    ++s.lines;
    s.start = std::min(s.start, entry.timestamp);
    s.stop = std::max(s.stop, entry.timestamp);
    s.numeric = s.numeric && hasNumericValue(entry);
    const std::string src(sourceApp(entry.src));
    if (std::find(s.sources.begin(), s.sources.end(), src) == s.sources.end())
      s.sources.push_back(src);
    if (!files.append(klogName(stem), entry.line)) {
      error = files.error();
      return false;
    }

    auto detached = options_.detached.find(std::string(entry.var));
    if (detached == options_.detached.end()) continue;
    // The original reads the fields in lower case, keys and values both.
    const std::string value = tolower(std::string(trimmedValue(entry)));
    const auto pairs = csPairs(value);
    std::vector<std::string> keys(detached->second.begin(), detached->second.end());
    if (keys.empty()) {
      for (const auto& [key, v] : pairs) keys.push_back(key);
    }
    for (const std::string& key : keys) {
      const std::string lower = tolower(key);
      auto field =
          std::find_if(pairs.begin(), pairs.end(), [&](const auto& p) { return p.first == lower; });
      if (field == pairs.end()) continue;
      const std::string var = std::string(entry.var) + ":" + key;
      line = std::string(entry.time) + "  " + var + "  " + std::string(entry.src) + "  " +
             field->second;
      if (verbose) {
        *verbose << "Handling Detached: var: " << entry.var << ", dkey:" << key << "\n"
                 << "sval:" << value << ", dval:" << field->second << "\n"
                 << "newline:" << line << "\n";
      }
      if (summary[var].lines++ == 0) summary[var].start = entry.timestamp;
      summary[var].stop = entry.timestamp;
      if (!files.append(klogName(var), line)) {
        error = files.error();
        return false;
      }
    }
  }
  files_written_ = files.created();
  if (!files.closeAll()) {
    error = files.error();
    return false;
  }
  if (verbose) {
    *verbose << "Done writing to klog files. Total files: " << cached << "\n";
    if (cache_exceeded) {
      *verbose << "WARNING: Maximum concurrent fopen fileptr cache exceeded.\n"
               << "This is not an error, but the alog file pre-splitting    \n"
               << "phase will be slower in these cases.                     \n";
    }
    *verbose << "Total unique varnames: " << summary.size() << "\n";
  }

  std::ofstream out(options_.dir + "/summary.klog");
  out << "logfile=" << reader.path() << "\n";
  if (reader.logStart()) out << "logstart=" << doubleToString(*reader.logStart(), 5) << "\n";
  out << "min_time=" << doubleToString(start, 5) << "\nmax_time=" << doubleToString(stop, 5)
      << "\n";
  for (const auto& [stem, s] : summary) {
    out << "var=" << stem << ",lines=" << s.lines << ",start=" << doubleToString(s.start, 5)
        << ",stop=" << doubleToString(s.stop, 5) << ",type=" << (s.numeric ? "double" : "string")
        << ",srcs=";
    for (size_t i = 0; i < s.sources.size(); ++i) out << (i ? ":" : "") << s.sources[i];
    out << "\n";
  }
  ++files_written_;
  if (!out) {
    error = "cannot write " + options_.dir + "/summary.klog";
    return false;
  }
  return true;
}
