#include "ProgramLocator.h"

#include <unistd.h>

#include <filesystem>

#include "MBUtils.h"

namespace {

bool isExecutable(const std::string& path) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec) && access(path.c_str(), X_OK) == 0;
}

}  // namespace

std::string executableDirectory() {
  std::error_code ec;
  std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? "" : self.parent_path().string();
}

std::optional<std::string> locateProgram(const std::string& name, const std::string& own_dir,
                                         const std::string& path_env) {
  if (name.empty()) return std::nullopt;
  if (name.find('/') != std::string::npos) {
    if (isExecutable(name)) return name;
    return std::nullopt;
  }
  if (!own_dir.empty() && isExecutable(own_dir + "/" + name)) return own_dir + "/" + name;
  for (const std::string& dir : parseString(path_env, ':')) {
    // An empty PATH entry means the working directory, as for the shell.
    std::string candidate = (dir.empty() ? "." : dir) + "/" + name;
    if (isExecutable(candidate)) return candidate;
  }
  return std::nullopt;
}
