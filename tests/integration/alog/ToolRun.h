// Runs an alog tool from MOOSIVP_BIN through the shell, capturing stdout, stderr and the
// exit code, as a user would run it.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

inline std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct ToolResult {
  int code = -1;
  std::string out;
  std::string err;
};

// A scratch folder removed at the end of the test.
struct ScratchDir {
  std::filesystem::path path;
  ScratchDir() {
    path = std::filesystem::temp_directory_path() /
           ("alog_it_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::create_directories(path);
  }
  ~ScratchDir() { std::filesystem::remove_all(path); }
  static inline int counter = 0;
};

inline std::string binDir() {
  const char* bin = std::getenv("MOOSIVP_BIN");
  return bin ? bin : "";
}

inline std::filesystem::path fixtures() {
  const char* shared = std::getenv("MOOSIVP_SHARED");
  return std::filesystem::path(shared ? shared : "") / "fixtures" / "logs";
}

// `args` is pasted into a shell command line; `dir` is the working directory.
inline ToolResult runTool(const std::string& tool, const std::string& args,
                          const std::filesystem::path& dir, const std::string& stdin_text = "") {
  ScratchDir io;
  const auto out = io.path / "out", err = io.path / "err", in = io.path / "in";
  std::ofstream(in) << stdin_text;
  const std::string cmd = "cd '" + dir.string() + "' && '" + binDir() + "/" + tool + "' " + args +
                          " <'" + in.string() + "' >'" + out.string() + "' 2>'" + err.string() +
                          "'";
  const int status = std::system(cmd.c_str());
  ToolResult r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readFile(out);
  r.err = readFile(err);
  return r;
}
