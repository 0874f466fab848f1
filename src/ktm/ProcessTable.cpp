#include "ProcessTable.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string link(const fs::path& path) {
  std::error_code ec;
  std::string target = fs::read_symlink(path, ec).string();
  // A program rebuilt while it runs shows as "/path/prog (deleted)".
  const std::string deleted = " (deleted)";
  if (target.size() > deleted.size() &&
      target.compare(target.size() - deleted.size(), deleted.size(), deleted) == 0)
    target.resize(target.size() - deleted.size());
  return target;
}

}  // namespace

bool readProcess(const std::string& proc_root, pid_t pid, ProcessInfo& info) {
  const fs::path dir = fs::path(proc_root) / std::to_string(pid);
  // stat: "pid (comm) S ppid ..."; comm may hold blanks and parentheses, so read after the
  // last ')'.
  const std::string stat = slurp(dir / "stat");
  const size_t close = stat.rfind(')');
  if (close == std::string::npos) return false;
  std::istringstream rest(stat.substr(close + 1));
  info = ProcessInfo{};
  info.pid = pid;
  if (!(rest >> info.state >> info.ppid)) return false;
  std::istringstream status(slurp(dir / "status"));
  for (std::string line; std::getline(status, line);)
    if (line.rfind("Uid:", 0) == 0) {
      std::istringstream(line.substr(4)) >> info.uid;
      break;
    }
  const std::string cmdline = slurp(dir / "cmdline");
  std::string arg;
  for (char c : cmdline) {
    if (c == '\0') {
      info.argv.push_back(arg);
      arg.clear();
    } else {
      arg += c;
    }
  }
  if (!arg.empty()) info.argv.push_back(arg);
  info.cwd = link(dir / "cwd");
  info.exe = link(dir / "exe");
  return true;
}

std::vector<ProcessInfo> readProcessTable(const std::string& proc_root) {
  std::vector<ProcessInfo> out;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(proc_root, ec)) {
    const std::string name = e.path().filename().string();
    if (name.empty() ||
        !std::all_of(name.begin(), name.end(), [](unsigned char c) { return std::isdigit(c); }))
      continue;
    ProcessInfo info;
    if (readProcess(proc_root, static_cast<pid_t>(std::stol(name)), info)) out.push_back(info);
  }
  return out;
}
