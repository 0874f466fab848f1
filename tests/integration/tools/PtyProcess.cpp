#include "PtyProcess.h"

#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <stdexcept>
#include <thread>

#include "TestProcess.h"

namespace {
using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}
}  // namespace

PtyProcess::PtyProcess(const std::string& program, const std::vector<std::string>& args) {
  const std::string path =
      program.find('/') == std::string::npos ? moos::test::binaryPath(program) : program;
  std::vector<std::string> argv_s = {path};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);

  winsize size{};
  size.ws_row = 60;
  size.ws_col = 200;
  pid_ = forkpty(&master_, nullptr, nullptr, &size);
  if (pid_ < 0) throw std::runtime_error("PtyProcess: forkpty failed");
  if (pid_ == 0) {
    execv(path.c_str(), argv.data());
    _exit(127);
  }
}

PtyProcess::~PtyProcess() {
  if (pid_ > 0 && !status_) {
    kill(pid_, SIGTERM);
    if (!waitExit(3)) {
      kill(pid_, SIGKILL);
      int st = 0;
      waitpid(pid_, &st, 0);
    }
  }
  if (master_ >= 0) close(master_);
}

void PtyProcess::type(const std::string& keys) {
  size_t done = 0;
  while (done < keys.size()) {
    ssize_t n = write(master_, keys.data() + done, keys.size() - done);
    if (n <= 0) return;
    done += static_cast<size_t>(n);
  }
}

void PtyProcess::readFor(double timeout_s) {
  pollfd p{master_, POLLIN, 0};
  if (poll(&p, 1, static_cast<int>(timeout_s * 1000)) <= 0) return;
  char buf[4096];
  ssize_t n = read(master_, buf, sizeof(buf));
  if (n > 0) out_.append(buf, static_cast<size_t>(n));
}

bool PtyProcess::waitForOutput(const std::string& needle, double timeout_s) {
  const auto start = Clock::now();
  while (out_.find(needle) == std::string::npos) {
    double left = timeout_s - secondsSince(start);
    if (left <= 0) return false;
    readFor(std::min(left, 0.1));
  }
  return true;
}

void PtyProcess::drain(double seconds) {
  const auto start = Clock::now();
  for (double left = seconds; left > 0; left = seconds - secondsSince(start)) readFor(left);
}

void PtyProcess::mark() {
  readFor(0);
  out_.clear();
}

std::optional<int> PtyProcess::waitExit(double timeout_s) {
  const auto start = Clock::now();
  while (!status_) {
    int st = 0;
    if (waitpid(pid_, &st, WNOHANG) == pid_) {
      status_ = st;
      break;
    }
    if (secondsSince(start) > timeout_s) break;
    readFor(0.02);  // keep the terminal drained so the child never blocks writing
  }
  return status_;
}
