// IvP solver and build-tool benchmark. Prints one key=value line per measurement; solve
// times are CPU time per solve (construct the problem, add the functions, solve), averaged,
// and compared with brute force in the same run.
#include <cmath>
#include <cstdio>
#include <ctime>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "AOF_Gaussian.h"
#include "BruteForceSolver.h"
#include "IvPProblem.h"
#include "OF_Coupler.h"
#include "OF_Reflector.h"
#include "ZAIC_PEAK.h"

namespace {

// Process CPU seconds: on a shared machine this measures our work, not the wait for a core.
double cpuNow() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + ts.tv_nsec * 1e-9;
}

double wallNow() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + ts.tv_nsec * 1e-9;
}

struct Timing {
  double cpu = 0;   // mean CPU seconds per call
  double wall = 0;  // mean wall seconds per call
};

// Repeats fn until at least min_seconds of CPU time have been used (or max_calls made).
Timing timeIt(const std::function<void()>& fn, double min_seconds = 0.3, int max_calls = 100000) {
  int calls = 0;
  const double cpu0 = cpuNow(), wall0 = wallNow();
  double elapsed = 0;
  do {
    fn();
    ++calls;
    elapsed = cpuNow() - cpu0;
  } while (elapsed < min_seconds && calls < max_calls);
  return {elapsed / calls, (wallNow() - wall0) / calls};
}

double angleDiff(double a, double b) {
  double d = std::fmod(std::fabs(a - b), 360.0);
  return d > 180 ? 360 - d : d;
}

// A waypoint-like utility over course and speed: best heading toward `bearing` at
// `speed`, the value of a course falling off with the cosine of its error.
class AOF_Transit : public AOF {
 public:
  AOF_Transit(IvPDomain d, double bearing, double speed)
      : AOF(d), m_bearing(bearing), m_speed(speed) {}
  double evalPoint(std::vector<double> p) override {
    const double c = extract("course", p), s = extract("speed", p);
    const double closing = std::cos(angleDiff(c, m_bearing) * M_PI / 180) * s;
    return 50 + 12 * closing - 8 * std::fabs(s - m_speed);
  }

 private:
  double m_bearing, m_speed;
};

// A collision-avoidance-like utility: courses near `bearing` are bad, more so when fast.
class AOF_Avoid : public AOF {
 public:
  AOF_Avoid(IvPDomain d, double bearing) : AOF(d), m_bearing(bearing) {}
  double evalPoint(std::vector<double> p) override {
    const double c = extract("course", p), s = extract("speed", p);
    const double near = std::exp(-std::pow(angleDiff(c, m_bearing) / 25.0, 2));
    return 100 - 90 * near * (0.3 + s / 4.0);
  }

 private:
  double m_bearing;
};

// A depth-aware transit for the 3-D problem.
class AOF_DepthTransit : public AOF {
 public:
  AOF_DepthTransit(IvPDomain d, double bearing, double depth)
      : AOF(d), m_bearing(bearing), m_depth(depth) {}
  double evalPoint(std::vector<double> p) override {
    const double c = extract("course", p), s = extract("speed", p), z = extract("depth", p);
    const double closing = std::cos(angleDiff(c, m_bearing) * M_PI / 180) * s;
    return 60 + 10 * closing - std::fabs(z - m_depth) / 10 - 3 * std::fabs(s - 2);
  }

 private:
  double m_bearing, m_depth;
};

IvPFunction* reflect(AOF& aof, int pieces) {
  OF_Reflector r(&aof);
  r.create(pieces);
  return r.extractIvPFunction();
}

IvPFunction* zaicCoupled(const IvPDomain& d, double course, double speed) {
  ZAIC_PEAK crs(d, "course");
  crs.setSummit(course);
  crs.setPeakWidth(0);
  crs.setBaseWidth(180);
  crs.setSummitDelta(0);
  crs.setValueWrap(true);
  ZAIC_PEAK spd(d, "speed");
  spd.setSummit(speed);
  spd.setPeakWidth(0.5);
  spd.setBaseWidth(1.0);
  spd.setSummitDelta(0.8);
  OF_Coupler coupler;
  return coupler.couple(crs.extractIvPFunction(), spd.extractIvPFunction(), 50, 50);
}

IvPFunction* depthZaic(const IvPDomain& d, double depth) {
  ZAIC_PEAK z(d, "depth");
  z.setSummit(depth);
  z.setPeakWidth(20);
  z.setBaseWidth(100);
  z.setSummitDelta(30);
  return z.extractIvPFunction();
}

struct Problem {
  std::string name;
  IvPDomain domain;
  std::vector<std::unique_ptr<IvPFunction>> fs;
};

void runProblem(Problem& p) {
  int pieces = 0;
  std::vector<const IvPFunction*> view;
  for (auto& f : p.fs) {
    pieces += f->size();
    view.push_back(f.get());
  }
  auto solveOnce = [&](const std::vector<double>* seed, IvPProblem*& out) {
    auto* prob = new IvPProblem(p.domain);
    for (auto& f : p.fs) prob->addOF(f.get());
    if (seed) prob->setSeed(*seed);
    prob->solve();
    out = prob;
  };
  IvPProblem* first = nullptr;
  solveOnce(nullptr, first);
  std::vector<double> decision;
  for (unsigned int d = 0; d < p.domain.size(); ++d)
    decision.push_back(first->getResult(p.domain.getVarName(d)));
  const double value = first->getResultVal();
  const unsigned long long nodes_unseeded = first->getNodeCount();
  delete first;

  // The helm seeds each solve with the previous decision; time both ways.
  unsigned long long nodes_seeded = 0;
  const Timing seeded = timeIt([&] {
    IvPProblem* prob = nullptr;
    solveOnce(&decision, prob);
    nodes_seeded = prob->getNodeCount();
    delete prob;
  });
  const Timing unseeded = timeIt([&] {
    IvPProblem* prob = nullptr;
    solveOnce(nullptr, prob);
    delete prob;
  });
  BruteForceResult oracle;
  std::string err;
  bool ok = true;
  const Timing brute = timeIt([&] { ok = bruteForceSolve(p.domain, view, oracle, err); }, 0.5, 5);
  const bool exact =
      ok && std::fabs(value - oracle.value) <= 1e-9 * std::max(1.0, std::fabs(oracle.value));
  std::printf(
      "problem=%s points=%.0f functions=%zu pieces=%d solve_us=%.2f solve_unseeded_us=%.2f "
      "brute_us=%.1f speedup=%.0f speedup_unseeded=%.0f solve_wall_us=%.2f brute_wall_us=%.1f "
      "nodes=%llu nodes_unseeded=%llu exact=%d\n",
      p.name.c_str(), p.domain.getTotalPts(), p.fs.size(), pieces, seeded.cpu * 1e6,
      unseeded.cpu * 1e6, brute.cpu * 1e6, brute.cpu / seeded.cpu, brute.cpu / unseeded.cpu,
      seeded.wall * 1e6, brute.wall * 1e6, nodes_seeded, nodes_unseeded, exact ? 1 : 0);
  std::fflush(stdout);
}

IvPDomain courseSpeed() {
  IvPDomain d;
  d.addDomain("course", 0, 359, 360);
  d.addDomain("speed", 0, 4, 41);
  return d;
}

void buildTimes() {
  IvPDomain g;
  g.addDomain("x", -250, 250, 501);
  g.addDomain("y", -250, 250, 501);
  AOF_Gaussian aof(g);
  aof.setParam("xcent", 50);
  aof.setParam("ycent", -150);
  aof.setParam("sigma", 32.4);
  aof.setParam("range", 150);
  auto reflectTime = [&](const std::string& name, const std::function<void(OF_Reflector&)>& setup) {
    int pieces = 0;
    const double t = timeIt([&] {
                       OF_Reflector r(&aof);
                       setup(r);
                       pieces = r.create();
                       delete r.extractIvPFunction();
                     }).cpu;
    std::printf("build=%s pieces=%d build_ms=%.3f\n", name.c_str(), pieces, t * 1e3);
  };
  reflectTime("reflector_gaussian_501x501_1000",
              [](OF_Reflector& r) { r.setParam("uniform_amount", 1000); });
  reflectTime("reflector_gaussian_501x501_5000",
              [](OF_Reflector& r) { r.setParam("uniform_amount", 5000); });
  reflectTime("reflector_smart_1000_plus_400", [](OF_Reflector& r) {
    r.setParam("uniform_amount", 1000);
    r.setParam("smart_amount", 400);
  });
  reflectTime("reflector_directed_49_refine_5", [](OF_Reflector& r) {
    r.setParam("uniform_amount", 50);
    r.setParam("refine_region", "native @ x:-50:150,y:-250:-50");
    r.setParam("refine_piece", "discrete @ x:5,y:5");
  });
  reflectTime("reflector_autopeak_1000", [](OF_Reflector& r) {
    r.setParam("uniform_amount", 1000);
    r.setParam("auto_peak", "true");
  });

  IvPDomain cs = courseSpeed();
  int pieces = 0;
  double t = timeIt([&] {
               ZAIC_PEAK z(cs, "course");
               z.setSummit(135);
               z.setBaseWidth(180);
               z.setSummitDelta(0);
               z.setValueWrap(true);
               IvPFunction* f = z.extractIvPFunction();
               pieces = f->size();
               delete f;
             }).cpu;
  std::printf("build=zaic_peak_course_360 pieces=%d build_us=%.2f\n", pieces, t * 1e6);
  t = timeIt([&] {
        IvPFunction* f = zaicCoupled(cs, 135, 2.0);
        pieces = f->size();
        delete f;
      }).cpu;
  std::printf("build=zaic_course_speed_coupled pieces=%d build_us=%.2f\n", pieces, t * 1e6);
  AOF_Transit transit(cs, 40, 2.5);
  t = timeIt([&] {
        IvPFunction* f = reflect(transit, 1000);
        pieces = f->size();
        delete f;
      }).cpu;
  std::printf("build=reflector_course_speed_1000 pieces=%d build_ms=%.3f\n", pieces, t * 1e3);
}

}  // namespace

// With arguments, only the named problems (and "build" for the build timings) run.
int main(int argc, char** argv) {
  auto wanted = [&](const std::string& name) {
    if (argc < 2) return true;
    for (int i = 1; i < argc; ++i)
      if (name == argv[i]) return true;
    return false;
  };
  if (wanted("alpha_like")) {
    Problem p{"alpha_like", courseSpeed(), {}};
    AOF_Transit a(p.domain, 40, 2.5), b(p.domain, 95, 3.0);
    // A 1,250-piece request gives about 1,000 pieces on this domain.
    p.fs.emplace_back(reflect(a, 1250));
    p.fs.emplace_back(reflect(b, 1250));
    p.fs[0]->setPWT(100);
    p.fs[1]->setPWT(60);
    runProblem(p);
  }
  if (wanted("busy_helm")) {
    Problem p{"busy_helm", courseSpeed(), {}};
    const double zaic_course[] = {30, 80, 200, 310}, zaic_speed[] = {1.5, 2.0, 2.5, 3.5};
    for (int i = 0; i < 4; ++i) {
      p.fs.emplace_back(zaicCoupled(p.domain, zaic_course[i], zaic_speed[i]));
      p.fs.back()->setPWT(40 + 20 * i);
    }
    AOF_Transit t1(p.domain, 60, 2.0), t2(p.domain, 120, 3.0);
    AOF_Avoid v1(p.domain, 70), v2(p.domain, 250);
    AOF* aofs[] = {&t1, &t2, &v1, &v2};
    for (int i = 0; i < 4; ++i) {
      p.fs.emplace_back(reflect(*aofs[i], 2000));
      p.fs.back()->setPWT(i < 2 ? 100 : 200);
    }
    runProblem(p);
  }
  if (wanted("three_d_depth")) {
    Problem p{"three_d_depth", courseSpeed(), {}};
    p.domain.addDomain("depth", 0, 500, 101);
    AOF_DepthTransit d1(p.domain, 45, 120), d2(p.domain, 100, 300);
    p.fs.emplace_back(reflect(d1, 2000));
    p.fs.emplace_back(reflect(d2, 2000));
    p.fs.emplace_back(zaicCoupled(p.domain, 60, 2.0));
    p.fs.emplace_back(depthZaic(p.domain, 200));
    AOF_Avoid v(p.domain, 70);
    p.fs.emplace_back(reflect(v, 1000));
    const double w[] = {100, 80, 50, 70, 150};
    for (int i = 0; i < 5; ++i) p.fs[i]->setPWT(w[i]);
    runProblem(p);
  }
  if (wanted("twenty_by_5000")) {
    Problem p{"twenty_by_5000", courseSpeed(), {}};
    for (int i = 0; i < 20; ++i) {
      std::unique_ptr<AOF> aof;
      if (i % 2 == 0)
        aof = std::make_unique<AOF_Transit>(p.domain, 17.0 * i, 1.0 + 0.15 * i);
      else
        aof = std::make_unique<AOF_Avoid>(p.domain, 23.0 * i);
      p.fs.emplace_back(reflect(*aof, 5000));
      p.fs.back()->setPWT(10 + 5 * i);
    }
    runProblem(p);
  }
  if (wanted("build")) buildTimes();
  return 0;
}
