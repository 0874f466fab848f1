// A private temporary folder for one logger unit test, removed with everything in it when
// the test ends.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

struct LoggerTestDir {
  std::filesystem::path path;
  LoggerTestDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "logger_unit_XXXXXX").string();
    path = ::mkdtemp(tmpl.data());
  }
  ~LoggerTestDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::string str() const { return path.string(); }
};

inline std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
