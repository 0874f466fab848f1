// Temporary files for the alog unit tests: each test writes a small log, runs a unit on
// it, and the file is removed when the helper goes out of scope.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

struct TempFile {
  std::filesystem::path path;
  explicit TempFile(const std::string& content = "") {
    path = std::filesystem::temp_directory_path() /
           ("alog_unit_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + ".alog");
    std::ofstream(path, std::ios::binary) << content;
  }
  ~TempFile() { std::filesystem::remove(path); }
  std::string str() const { return path.string(); }
  std::string read() const {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  static inline int counter = 0;
};

// A small log in the original pLogger's layout.
inline const char* kSmallLog =
    "%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%\n"
    "%% LOG FILE:       ./x/x.alog\n"
    "%% FILE OPENED ON  Thu Jan  1 00:00:00 1970\n"
    "%% LOGSTART           1000.5\n"
    "%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%\n"
    "-1.00000        DB_TIME              MOOSDB_alpha    1000.00000   \n"
    "1.00000         NAV_X                uSimMarineV22   1.00000      \n"
    "2.00000         DEPLOY               pHelmIvP:HELM_VAR_INIT false \n"
    "3.00000         NAV_X                uSimMarineV22   2.00000      \n"
    "2.50000         WFLAG                pHelmIvP:38:waypt_survey waypoints=1,x=2 \n"
    "3.00000         NAV_X                uSimMarineV22   2.00000      \n"
    "4.00000         NAV_Y                uSimMarineV22   7.00000      \n";
