#include "AlogSplitter.h"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <memory>
#include <vector>

#include "AlogFormat.h"
#include "AlogReader.h"
#include "KlogFileCache.h"
#include "MBUtils.h"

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
std::vector<std::pair<std::string, std::string>> csPairs(std::string_view value) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const std::string& part : parseString(std::string(value), ',')) {
    const size_t eq = part.find('=');
    if (eq == std::string::npos) continue;
    out.emplace_back(stripBlankEnds(part.substr(0, eq)), stripBlankEnds(part.substr(eq + 1)));
  }
  return out;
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
  std::string stem = alog_path;
  if (stem.size() > 5 && stem.substr(stem.size() - 5) == ".alog") stem.resize(stem.size() - 5);
  return stem + "_alvtmp";
}

bool AlogSplitter::run(AlogReader& reader, std::string& error) {
  if (::mkdir(options_.dir.c_str(), 0755) != 0) {
    error = "cannot create " + options_.dir + ": " + std::strerror(errno);
    return false;
  }
  std::vector<std::string> header;
  std::map<std::string, VarSummary> summary;
  std::unique_ptr<KlogFileCache> files;
  std::string line;
  double start = 0, stop = 0;
  bool any = false;

  AlogEntry entry;
  AlogLineKind kind;
  while (reader.next(entry, kind)) {
    if (kind == AlogLineKind::Comment && !files) {
      header.emplace_back(entry.line);
      continue;
    }
    if (kind != AlogLineKind::Entry) continue;
    if (!files)
      files = std::make_unique<KlogFileCache>(options_.dir, options_.max_open_files, header);

    start = any ? std::min(start, entry.timestamp) : entry.timestamp;
    stop = any ? std::max(stop, entry.timestamp) : entry.timestamp;
    any = true;
    std::string stem(entry.var);
    if (entry.var == "BHV_IPF") {
      // One IvP function file per behavior: the behavior is the source's last part.
      const size_t colon = entry.src.rfind(':');
      if (colon != std::string_view::npos) stem += "_" + std::string(entry.src.substr(colon + 1));
    }
    VarSummary& s = summary[stem];
    if (s.lines == 0) s.start = s.stop = entry.timestamp;
    ++s.lines;
    s.start = std::min(s.start, entry.timestamp);
    s.stop = std::max(s.stop, entry.timestamp);
    s.numeric = s.numeric && hasNumericValue(entry);
    const std::string src(sourceApp(entry.src));
    if (std::find(s.sources.begin(), s.sources.end(), src) == s.sources.end())
      s.sources.push_back(src);
    if (!files->append(klogName(stem), entry.line)) {
      error = files->error();
      return false;
    }

    auto detached = options_.detached.find(std::string(entry.var));
    if (detached == options_.detached.end()) continue;
    for (const auto& [key, value] : csPairs(trimmedValue(entry))) {
      if (!detached->second.empty() && !detached->second.count(key)) continue;
      const std::string var = std::string(entry.var) + ":" + key;
      line.clear();
      appendAlogEntry(line, entry.timestamp, var, entry.src, value);
      line.pop_back();  // appendAlogEntry ends the line; the cache adds its own '\n'
      if (!files->append(klogName(var), line)) {
        error = files->error();
        return false;
      }
    }
  }
  files_written_ = files ? files->created() : 0;
  if (files && !files->closeAll()) {
    error = files->error();
    return false;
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
