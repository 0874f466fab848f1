#include "OutOfTreeBuild.h"

#include <unistd.h>

#include <cstdlib>
#include <stdexcept>
#include <system_error>

namespace fs = std::filesystem;

namespace moos::test {

std::string requiredEnv(const char* name) {
  const char* value = std::getenv(name);
  if (!value) throw std::runtime_error(std::string("environment variable not set: ") + name);
  return value;
}

int runQuietly(const std::string& command) {
  return std::system((command + " > /dev/null 2>&1").c_str());
}

OutOfTreeBuild::OutOfTreeBuild(const std::string& prefix)
    : path_(fs::temp_directory_path() / (prefix + std::to_string(::getpid()))) {
  fs::create_directories(path_);
}

OutOfTreeBuild::~OutOfTreeBuild() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

fs::path OutOfTreeBuild::build(const std::string& source, const std::string& binary_name,
                               const std::string& cmake_args) {
  const fs::path dir = path_ / binary_name;
  for (const std::string& command :
       {"cmake -S " + source + " -B " + dir.string() + " " + cmake_args,
        "cmake --build " + dir.string()}) {
    if (const int status = runQuietly(command); status != 0)
      throw std::runtime_error(command + ": exit status " + std::to_string(status));
  }
  return dir;
}

}  // namespace moos::test
