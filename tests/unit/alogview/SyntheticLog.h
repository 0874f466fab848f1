// A small .alog written for a test: pLogger's header with a LOGSTART, then one line per
// post. The folder is removed with the object.
#pragma once

#include <stdlib.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

struct SyntheticLog {
  std::filesystem::path dir;
  std::string path;
  std::ofstream out;

  explicit SyntheticLog(const std::string& name = "synthetic.alog",
                        double logstart = 1000000000.0) {
    std::string tmpl = (std::filesystem::temp_directory_path() / "alogview_test.XXXXXX").string();
    dir = mkdtemp(tmpl.data());
    path = (dir / name).string();
    out.open(path);
    out << "%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%\n%% LOG FILE:       " << name
        << "\n%% LOGSTART           " << std::to_string(logstart) << "\n%%%%%%%%%%%%%%%%\n";
  }
  ~SyntheticLog() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  void post(double t, const std::string& var, const std::string& src, const std::string& value) {
    char time[32];
    std::snprintf(time, sizeof(time), "%.3f", t);
    out << time << "  " << var << "  " << src << "  " << value << " \n";
  }
  // A node report of `name` at (x, y) heading `hdg`.
  void report(double t, const std::string& name, double x, double y, double hdg = 90) {
    post(t, "NODE_REPORT_LOCAL", "pNodeReporter",
         "NAME=" + name + ",X=" + std::to_string(x) + ",Y=" + std::to_string(y) + ",SPD=1,HDG=" +
             std::to_string(hdg) + ",DEP=0,TYPE=kayak,COLOR=yellow,MODE=DRIVE,LENGTH=4");
  }
  void close() { out.close(); }
};
