#include "MatrixRunner.h"

#include <chrono>
#include <fstream>
#include <memory>
#include <sstream>
#include <thread>

#include "ChildProcess.h"
#include "RunLaunch.h"

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Running {
  MatrixRun run;
  ChildProcess child;
  Clock::time_point started;
};

}  // namespace

MatrixRunner::MatrixRunner(std::vector<MatrixMission> missions, MatrixOptions options,
                           std::string bin)
    : missions_(std::move(missions)), options_(std::move(options)), bin_(std::move(bin)) {}

ResultTable MatrixRunner::run(const std::vector<MatrixRun>& plan, const std::atomic<bool>& stop) {
  ResultTable table(options_.vars, options_.jobs);
  MatrixProgress progress;
  progress.total = static_cast<int>(plan.size());
  const Clock::time_point begin = Clock::now();
  std::vector<std::unique_ptr<Running>> running;
  size_t next = 0;
  auto report = [&](const MatrixRow* ended) {
    progress.running = static_cast<int>(running.size());
    progress.elapsed = since(begin);
    if (progress_) progress_(progress, ended);
  };
  auto finish = [&](Running& r, bool timed_out, bool interrupted, std::optional<int> code) {
    const MatrixMission& m = missions_[r.run.mission];
    if (!m.ours) {
      // Whatever the launch left running in its folder (pAntlers, their apps).
      ChildProcess ktm;
      std::string error;
      if (ktm.start({bin_ + "/ktm", "--dir=" + runWorkFolder(m, r.run)}, {}, r.run.dir,
                    r.run.dir + "/ktm_stop.log", error))
        ktm.stop(60);
    }
    MatrixRow row;
    row.run = r.run;
    row.mission = m.name;
    row.outcome = readOutcome(r.run.dir, slurp(r.run.dir + "/run.log"), code.value_or(-1),
                              timed_out, since(r.started), options_.vars);
    if (interrupted) {
      row.outcome.status = "error";
      row.outcome.note = "interrupted";
    }
    const bool ok = row.outcome.status == "pass" || row.outcome.status == "finished";
    ++progress.done;
    progress.pass += ok;
    progress.fail += !ok;
    table.add(row);
    return row;
  };
  // Original-style runs without their own namespaces share the host's fixed ports.
  auto limit = [&](const MatrixRun& r) {
    return !missions_[r.mission].ours && !isolate_ ? 1 : options_.jobs;
  };
  while ((next < plan.size() && !stop) || !running.empty()) {
    while (!stop && next < plan.size() && static_cast<int>(running.size()) < limit(plan[next])) {
      auto r = std::make_unique<Running>();
      r->run = plan[next++];
      const MatrixMission& m = missions_[r->run.mission];
      std::string error;
      bool ok = prepareRunFolder(m, r->run, error);
      if (ok) {
        const RunLaunch l = runLaunch(m, r->run, options_, bin_, isolate_);
        ok = r->child.start(l.argv, l.env, l.cwd, r->run.dir + "/run.log", error);
      }
      r->started = Clock::now();
      if (!ok) {
        MatrixRow row{r->run, m.name, RunOutcome{}};
        row.outcome.note = error;
        ++progress.done;
        ++progress.fail;
        table.add(row);
        report(&table.rows().back());
        continue;
      }
      running.push_back(std::move(r));
      report(nullptr);
    }
    bool changed = false;
    for (auto it = running.begin(); it != running.end();) {
      Running& r = **it;
      std::optional<int> code = r.child.poll();
      const bool late = !code && since(r.started) > options_.timeout;
      const bool interrupted = !code && !late && stop;
      if (late || interrupted) code = r.child.stop(10);
      if (!code) {
        ++it;
        continue;
      }
      const MatrixRow row = finish(r, late, interrupted, code);
      it = running.erase(it);
      report(&row);
      changed = true;
    }
    if (!changed) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return table;
}
