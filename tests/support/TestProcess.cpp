#include "TestProcess.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace moos::test {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

double elapsedSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// Polling interval for conditions on a child: short enough not to slow tests down.
constexpr auto kPoll = std::chrono::milliseconds(5);

}  // namespace

double cpuSeconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // Fields 14 and 15 (utime, stime) in clock ticks, counted after the ")" that ends the
  // command name (which may hold spaces).
  const size_t close = text.rfind(')');
  if (close == std::string::npos) return 0;
  std::istringstream rest(text.substr(close + 2));
  std::string field;
  double utime = 0, stime = 0;
  for (int i = 3; i <= 15 && rest >> field; ++i) {
    if (i == 14) utime = std::stod(field);
    if (i == 15) stime = std::stod(field);
  }
  return (utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

std::string binaryPath(const std::string& program) {
  if (program.find('/') != std::string::npos) return program;
  const char* bin = std::getenv("MOOSIVP_BIN");
  return std::string(bin && *bin ? bin : "./bin") + "/" + program;
}

TestProcess::TestProcess(const std::string& program, const std::vector<std::string>& args,
                         const std::vector<std::string>& env) {
  char tmpl[] = "/tmp/moosivp-proc-XXXXXX";
  if (!mkdtemp(tmpl)) throw std::runtime_error("mkdtemp failed: " + std::string(strerror(errno)));
  dir_ = tmpl;
  out_path_ = dir_ + "/stdout.txt";
  err_path_ = dir_ + "/stderr.txt";
  const std::string path = binaryPath(program);

  // Everything the child needs is prepared before fork(): after it only async-signal-safe
  // calls are allowed.
  std::vector<std::string> argv_s{path};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_s;
  for (char** e = environ; *e; ++e) {
    std::string entry = *e;
    const std::string name = entry.substr(0, entry.find('='));
    bool replaced = false;
    for (const auto& add : env)
      if (add.substr(0, add.find('=')) == name) replaced = true;
    if (!replaced) env_s.push_back(entry);
  }
  env_s.insert(env_s.end(), env.begin(), env.end());
  std::vector<char*> envp;
  for (auto& e : env_s) envp.push_back(e.data());
  envp.push_back(nullptr);

  const int out = ::open(out_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  const int err = ::open(err_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (out < 0 || err < 0) throw std::runtime_error("cannot create output files in " + dir_);
  pid_ = fork();
  if (pid_ == 0) {
    setpgid(0, 0);
    dup2(out, 1);
    dup2(err, 2);
    const int devnull = ::open("/dev/null", O_RDONLY);
    if (devnull >= 0) dup2(devnull, 0);
    execve(path.c_str(), argv.data(), envp.data());
    const char msg[] = "TestProcess: execve failed\n";
    [[maybe_unused]] auto n = write(2, msg, sizeof(msg) - 1);
    _exit(127);
  }
  ::close(out);
  ::close(err);
  if (pid_ < 0) throw std::runtime_error("fork failed: " + std::string(strerror(errno)));
  setpgid(pid_, pid_);  // also from the parent, so the group exists before we signal it
}

TestProcess::~TestProcess() {
  if (pid_ > 0) stop(SIGTERM, 3.0);
  std::error_code ec;
  std::filesystem::remove_all(dir_, ec);
}

std::string TestProcess::output() const { return readFile(out_path_); }
std::string TestProcess::errorOutput() const { return readFile(err_path_); }

bool TestProcess::waitForOutput(const std::string& needle, double timeout_s, bool on_stderr) {
  const auto start = std::chrono::steady_clock::now();
  for (;;) {
    const bool alive = running();
    if ((on_stderr ? errorOutput() : output()).find(needle) != std::string::npos) return true;
    if (!alive || elapsedSince(start) > timeout_s) return false;
    std::this_thread::sleep_for(kPoll);
  }
}

bool TestProcess::running() {
  if (status_) return false;
  int status = 0;
  const pid_t r = waitpid(pid_, &status, WNOHANG);
  if (r == pid_) status_ = status;
  return !status_;
}

std::optional<int> TestProcess::waitExit(double timeout_s) {
  const auto start = std::chrono::steady_clock::now();
  while (running()) {
    if (elapsedSince(start) > timeout_s) return std::nullopt;
    std::this_thread::sleep_for(kPoll);
  }
  return status_;
}

int TestProcess::stop(int signal, double timeout_s) {
  if (running()) {
    kill(-pid_, signal);
    if (!waitExit(timeout_s)) {
      kill(-pid_, SIGKILL);
      int status = 0;
      waitpid(pid_, &status, 0);
      status_ = status;
    }
  }
  return *status_;
}

}  // namespace moos::test
