// What pAntler's integration tests share: a mission folder with stand-in apps
// (fake_moos_app under several names) that report their argv and process group, and
// condition waits instead of sleeps.
#pragma once

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;

namespace antler_test {

inline bool waitFor(const std::function<bool()>& condition, double timeout_s) {
  auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return condition();
}

inline bool processGone(pid_t pid) { return kill(pid, 0) == -1 && errno == ESRCH; }

inline std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Started {
  pid_t pid = 0;
  pid_t pgid = 0;
  std::vector<std::string> argv;
  bool got_sigterm = false;
};

// A mission folder, a bin/ folder of stand-in apps and the folder they report to.
struct Community {
  fs::path root;
  fs::path bin;
  fs::path out;
  fs::path mission;

  Community() {
    std::string tmpl = (fs::temp_directory_path() / "pantler_test_XXXXXX").string();
    root = mkdtemp(tmpl.data());
    bin = root / "bin";
    out = root / "out";
    fs::create_directories(bin);
    fs::create_directories(out);
    for (const char* name : {"pFakeA", "pFakeB", "MOOSDB"})
      fs::create_symlink(FAKE_MOOS_APP, bin / name);
  }
  ~Community() {
    // Anything still alive is a test failure already; do not leave it running.
    for (const Started& s : started()) kill(s.pid, SIGKILL);
    std::error_code ec;
    fs::remove_all(root, ec);
  }

  void writeMission(const std::string& text) {
    mission = root / "alpha.moos";
    std::ofstream(mission) << text;
  }

  std::vector<std::string> env() const {
    return {"ANTLER_TEST_OUT=" + out.string(),
            "PATH=" + bin.string() + ":" + std::string(std::getenv("PATH"))};
  }

  std::vector<Started> started() const {
    std::vector<Started> all;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(out, ec)) {
      if (entry.path().extension() != ".argv") continue;
      Started s;
      s.pid = std::stoi(entry.path().stem().string());
      std::istringstream lines(readFile(entry.path()));
      std::string line;
      std::getline(lines, line);
      s.pgid = std::stoi(line.substr(5));
      while (std::getline(lines, line)) s.argv.push_back(line);
      s.got_sigterm = fs::exists(out / (entry.path().stem().string() + ".term"));
      all.push_back(s);
    }
    return all;
  }

  // The started app whose argv[position] is `name`.
  std::optional<Started> find(const std::string& name, size_t position = 2) const {
    for (const Started& s : started())
      if (s.argv.size() > position && s.argv[position] == name) return s;
    return std::nullopt;
  }
  // Its argument vector, empty if no such app started.
  std::vector<std::string> argvOf(const std::string& name, size_t position = 2) const {
    std::optional<Started> s = find(name, position);
    return s ? s->argv : std::vector<std::string>{};
  }
};

using Argv = std::vector<std::string>;


}  // namespace antler_test
