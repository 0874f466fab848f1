#include "BehaviorLibraryLoader.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#define BOOST_DLL_USE_STD_FS
#include <boost/dll/shared_library.hpp>

#include "MBUtils.h"

namespace fs = std::filesystem;

void loadBehaviorDirectory(const std::string& dir, BehaviorRegistry& registry,
                           LibraryLoadReport& report) {
  report.lines.push_back("  Loading directory: " + dir);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    report.errors.push_back("not a directory: " + dir);
    return;
  }
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (strBegins(name, "libBHV_") && strEnds(name, ".so")) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  for (const auto& path : files) {
    const std::string file = path.filename().string();
    const std::string type = file.substr(3, file.size() - 6);
    if (registry.knows(type)) continue;
    try {
      // rtld_now: a symbol the library lacks is a load error naming the file, not a crash
      // at the first call.
      auto lib = std::make_shared<boost::dll::shared_library>(
          path, boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
      if (!lib->has("createBehavior")) {
        report.lines.push_back("  About to load behavior library: " + type + " ... FAILED");
        report.errors.push_back(path.string() + ": no createBehavior() factory");
        continue;
      }
      auto& create = lib->get<CreateBehaviorFn>("createBehavior");
      registry.add(type, create, lib, path.string());
      report.lines.push_back("  About to load behavior library: " + type + " ... SUCCESS");
    } catch (const std::exception& e) {
      report.lines.push_back("  About to load behavior library: " + type + " ... FAILED");
      report.errors.push_back(path.string() + ": " + e.what());
    }
  }
}

std::vector<std::string> behaviorSearchPath(const std::vector<std::string>& behavior_dirs) {
  std::vector<std::string> dirs;
  auto add = [&dirs](const std::string& dir) {
    const std::string d = stripBlankEnds(dir);
    if (!d.empty() && std::find(dirs.begin(), dirs.end(), d) == dirs.end()) dirs.push_back(d);
  };
  if (const char* env = std::getenv("IVP_BEHAVIOR_DIRS"))
    for (const auto& dir : parseString(env, ':')) add(dir);
  for (const auto& dir : behavior_dirs) add(dir);
  add(MOOSIVP_BUILD_BEHAVIOR_DIR);
  return dirs;
}
