// A CMake project outside this tree (a behavior built against the SDK, say), configured and
// built in a scratch folder of its own:
//
//   moos::test::OutOfTreeBuild scratch("ivphelm_sdk_");   // $TMPDIR/ivphelm_sdk_<pid>
//   fs::path dir = scratch.build(example_dir, "from_tree",
//                                "-DIvPHelm_DIR=" + moos::test::requiredEnv("MOOSIVP_BUILD"));
//
// The commands' output is discarded. The destructor removes the scratch folder and all
// below it.
#pragma once

#include <filesystem>
#include <string>

namespace moos::test {

// The value of environment variable `name`; throws std::runtime_error naming it if unset.
std::string requiredEnv(const char* name);

// Runs `command` through the shell with its output discarded; std::system's status (0 when
// it succeeded).
int runQuietly(const std::string& command);

class OutOfTreeBuild {
 public:
  // Creates temp_directory_path()/<prefix><pid>.
  explicit OutOfTreeBuild(const std::string& prefix);
  ~OutOfTreeBuild();
  OutOfTreeBuild(const OutOfTreeBuild&) = delete;
  OutOfTreeBuild& operator=(const OutOfTreeBuild&) = delete;

  const std::filesystem::path& path() const { return path_; }

  // `cmake -S <source> -B path()/<binary_name> <cmake_args>`, then `cmake --build` of it.
  // Returns the build folder; throws std::runtime_error naming the command that failed.
  std::filesystem::path build(const std::string& source, const std::string& binary_name,
                              const std::string& cmake_args);

 private:
  std::filesystem::path path_;
};

}  // namespace moos::test
