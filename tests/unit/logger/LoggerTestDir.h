// A private temporary folder for one logger unit test, removed with everything in it when
// the test ends; and what the LogSession tests share.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "AlogFormat.h"
#include "LogSession.h"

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

// A session under `parent` named `stem` + the stamp (in UTC), LOGSTART `log_start`.
inline LogSessionOptions sessionOptions(const std::string& stem, const std::string& parent,
                                        double log_start) {
  LogSessionOptions o;
  o.stem = stem;
  o.parent = parent;
  o.utc = true;
  o.record.log_start = log_start;
  return o;
}

// The banner LogSession writes at the top of the file `path`.
inline std::string banner(const std::string& path, double log_start) {
  AlogHeaderInfo info;
  info.file_path = path;
  info.log_start = log_start;
  std::string out;
  appendAlogHeader(out, info);
  return out;
}
