// pMissionMatrix: missions run many times over a grid of launch.sh arguments, K at a time,
// each in its own folder (and, for the original's fixed-port missions, its own network
// namespace), with a results table. A command-line tool, not a MOOS app. docs/pmissionmatrix.md
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "MatrixRunner.h"
#include "ProgramLocator.h"
#include "RunLaunch.h"

namespace fs = std::filesystem;

namespace {

std::atomic<bool> g_stop{false};
extern "C" void onStop(int sig) {
  g_stop = true;
  std::signal(sig, SIG_DFL);  // a second one ends it at once
}

std::string defaultOut() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char name[64];
  std::strftime(name, sizeof name, "matrix_%Y%m%d_%H%M%S", &local);
  return name;
}

bool writeFile(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  return static_cast<bool>(out);
}

}  // namespace

int main(int argc, char* argv[]) {
  std::string error;
  bool help = false;
  auto options =
      parseMatrixCommandLine(std::vector<std::string>(argv + 1, argv + argc), error, help);
  if (help) return std::cout << kMatrixHelp, 0;
  if (!options) return std::cerr << "pMissionMatrix: " << error << "\n", 2;
  std::vector<MatrixMission> missions;
  for (const std::string& m : options->missions) {
    auto mission = inspectMission(m, error);
    if (!mission) return std::cerr << "pMissionMatrix: " << error << "\n", 2;
    missions.push_back(*mission);
  }
  if (options->out.empty()) options->out = defaultOut();
  std::error_code ec;
  fs::create_directories(options->out, ec);
  options->out = fs::absolute(options->out).string();
  const std::vector<MatrixRun> plan = planRuns(missions, *options);

  bool isolate = options->isolate;
  bool any_original = false;
  for (const MatrixMission& m : missions) any_original = any_original || !m.ours;
  if (any_original && isolate) {
    const std::string why = isolationUnavailable();
    if (!why.empty()) {
      std::cerr << "pMissionMatrix: " << why << "; the original-style missions run one at a time\n";
      isolate = false;
    }
  }
  if (options->dry_run) {
    for (const MatrixRun& r : plan) {
      std::cout << r.index << " " << missions[r.mission].name << " " << r.dir;
      for (const std::string& a : r.args) std::cout << " " << a;
      std::cout << "\n";
    }
    return 0;
  }

  // Our programs: beside this one (build/bin or an install), as pAntler finds its apps.
  const std::string bin = executableDirectory();
  MatrixRunner runner(missions, *options, bin);
  runner.setIsolation(isolate);
  const bool bar = options->progress.value_or(::isatty(1) != 0);
  runner.onProgress([&](const MatrixProgress& p, const MatrixRow* ended) {
    if (bar) {
      std::cout << "\r" << progressLine(p) << std::flush;
    } else if (ended) {
      std::cout << "run " << ended->run.index << "/" << p.total << " " << ended->mission
                << (ended->run.cell.empty() ? "" : " (" + ended->run.cell + ")") << ": "
                << ended->outcome.status << ", " << ended->outcome.wall_time << " s"
                << (ended->outcome.note.empty() ? "" : " (" + ended->outcome.note + ")") << "\n"
                << std::flush;
    }
  });
  std::signal(SIGINT, onStop);
  std::signal(SIGTERM, onStop);
  const auto begin = std::chrono::steady_clock::now();
  const ResultTable table = runner.run(plan, g_stop);
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  if (bar) std::cout << "\n";
  const std::string summary = table.summary(elapsed);
  const bool written = writeFile(options->out + "/results.csv", table.csv()) &&
                       writeFile(options->out + "/summary.txt", summary);
  std::cout << summary << "results: " << options->out << "/results.csv, summary.txt\n";
  if (!written)
    std::cerr << "pMissionMatrix: could not write the results in " << options->out << "\n";
  if (g_stop) return 130;
  return table.allPassed() && written ? 0 : 1;
}
