#include <boost/test/unit_test.hpp>
#include <cmath>
#include <memory>
#include <random>

#include "BruteForceSolver.h"
#include "IvPProblem.h"
#include "RandomIvPFunctions.h"

namespace {

bool closeRel(double a, double b) { return std::fabs(a - b) <= 1e-9 * std::max(1.0, std::fabs(b)); }

IvPDomain courseSpeed() {
  IvPDomain d;
  d.addDomain("course", 0, 359, 360);
  d.addDomain("speed", 0, 4, 41);
  return d;
}

// A function of one variable whose value is -|index - peak| * slope + top, in two pieces.
IvPFunction* vee(const IvPDomain& dom, const std::string& var, int peak, double slope, double top) {
  IvPDomain sub;
  int v = dom.getIndex(var);
  sub.addDomain(var, dom.getVarLow(v), dom.getVarHigh(v), dom.getVarPoints(v));
  auto* map = new PDMap(sub);
  IvPBox left(1), right(1);
  left.setPTS(0, 0, peak);
  left.setWT(0, slope);
  left.setWT(1, top - slope * peak);
  map->addBox(left);
  if (peak + 1 < static_cast<int>(sub.getVarPoints(0))) {
    right.setPTS(0, peak + 1, sub.getVarPoints(0) - 1);
    right.setWT(0, -slope);
    right.setWT(1, top + slope * peak);
    map->addBox(right);
  }
  map->updateGrid();
  return new IvPFunction(map);
}

}  // namespace

BOOST_AUTO_TEST_CASE(two_decoupled_peaks) {
  IvPDomain dom = courseSpeed();
  std::unique_ptr<IvPFunction> crs(vee(dom, "course", 120, 1.0, 100));
  std::unique_ptr<IvPFunction> spd(vee(dom, "speed", 20, 2.0, 100));
  crs->setPWT(100);
  spd->setPWT(50);
  IvPProblem p(dom);
  BOOST_REQUIRE(p.addOF(crs.get()));
  BOOST_REQUIRE(p.addOF(spd.get()));
  BOOST_REQUIRE(p.solve());
  BOOST_CHECK_EQUAL(p.getResult("course"), 120);
  BOOST_CHECK_CLOSE(p.getResult("speed"), 2.0, 1e-9);
  BOOST_CHECK_CLOSE(p.getResultVal(), 100 * 100 + 50 * 100, 1e-12);
  BOOST_CHECK(p.hasDecision("course") && p.hasDecision("speed"));
}

BOOST_AUTO_TEST_CASE(missing_variable_is_reported) {
  IvPDomain dom = courseSpeed();
  std::unique_ptr<IvPFunction> crs(vee(dom, "course", 10, 1.0, 100));
  IvPProblem p(dom);
  BOOST_REQUIRE(p.addOF(crs.get()));
  BOOST_CHECK(!p.solve());
  BOOST_REQUIRE_EQUAL(p.getMissingVars().size(), 1u);
  BOOST_CHECK_EQUAL(p.getMissingVars()[0], "speed");
  BOOST_CHECK_EQUAL(p.getResult("course"), 10);  // the covered variable is still decided
  BOOST_CHECK(!p.hasDecision("speed"));

  IvPDomain opt = courseSpeed();
  opt.setVarOptional("speed", true);
  IvPProblem q(opt);
  BOOST_REQUIRE(q.addOF(crs.get()));
  BOOST_CHECK(q.solve());
  BOOST_CHECK(q.getMissingVars().empty());
  BOOST_CHECK(!q.hasDecision("speed"));
}

BOOST_AUTO_TEST_CASE(bad_functions_are_refused) {
  IvPDomain dom = courseSpeed();
  IvPProblem p(dom);
  BOOST_CHECK(!p.addOF(nullptr));
  BOOST_CHECK(!p.solve());
  BOOST_CHECK_EQUAL(p.getError(), "no objective functions");

  IvPDomain other;
  other.addDomain("depth", 0, 100, 101);
  std::unique_ptr<IvPFunction> f(vee(other, "depth", 5, 1, 1));
  BOOST_CHECK(!p.addOF(f.get()));
  BOOST_CHECK(p.getError().find("depth is not in the domain") != std::string::npos);

  IvPDomain wrong;
  wrong.addDomain("speed", 0, 5, 41);  // same name, different extents
  std::unique_ptr<IvPFunction> g(vee(wrong, "speed", 5, 1, 1));
  BOOST_CHECK(!p.addOF(g.get()));
  BOOST_CHECK(p.getError().find("extents") != std::string::npos);

  std::unique_ptr<IvPFunction> empty(new IvPFunction(new PDMap(dom)));
  BOOST_CHECK(!p.addOF(empty.get()));

  auto* map = new PDMap(dom);
  IvPBox out(2);
  out.setPTS(0, 0, 400);
  out.setPTS(1, 0, 40);
  map->addBox(out);
  std::unique_ptr<IvPFunction> h(new IvPFunction(map));
  BOOST_CHECK(!p.addOF(h.get()));
  BOOST_CHECK_EQUAL(p.getOFCount(), 0);

  IvPProblem none{IvPDomain()};
  BOOST_CHECK(!none.solve());
}

BOOST_AUTO_TEST_CASE(seed_wins_ties_and_results_are_deterministic) {
  IvPDomain dom = courseSpeed();
  // A plateau: every course is equally good.
  IvPDomain sub;
  sub.addDomain("course", 0, 359, 360);
  auto* map = new PDMap(sub);
  IvPBox all(1);
  all.setPTS(0, 0, 359);
  all.setWT(1, 50);
  map->addBox(all);
  std::unique_ptr<IvPFunction> flat(new IvPFunction(map));
  std::unique_ptr<IvPFunction> spd(vee(dom, "speed", 30, 1.0, 10));
  IvPProblem p(dom);
  p.addOF(flat.get());
  p.addOF(spd.get());
  p.setSeed({212, 3.0});
  BOOST_REQUIRE(p.solve());
  BOOST_CHECK_EQUAL(p.getResult("course"), 212);
  BOOST_CHECK_CLOSE(p.getResult("speed"), 3.0, 1e-9);
  p.clearSeed();
  BOOST_REQUIRE(p.solve());
  std::vector<int> first = p.getResultIndices();
  BOOST_REQUIRE(p.solve());
  BOOST_CHECK(first == p.getResultIndices());
}

BOOST_AUTO_TEST_CASE(zero_and_negative_weights) {
  IvPDomain dom = courseSpeed();
  std::unique_ptr<IvPFunction> a(vee(dom, "course", 100, 1.0, 100));
  std::unique_ptr<IvPFunction> b(vee(dom, "course", 200, 1.0, 100));
  a->setPWT(0);
  b->setPWT(-1);  // a penalty peaked at 200: the best course is as far from it as possible
  std::unique_ptr<IvPFunction> s(vee(dom, "speed", 0, 1.0, 0));
  IvPProblem p(dom);
  p.addOF(a.get());
  p.addOF(b.get());
  p.addOF(s.get());
  BOOST_REQUIRE(p.solve());
  BOOST_CHECK_EQUAL(p.getResult("course"), 0);
  BOOST_CHECK_CLOSE(p.getResultVal(), 100.0, 1e-9);
}

// The solver against brute force on thousands of random problems: 1-20 functions of
// 1-5000 pieces over 1-3 variables, uniform and non-uniform pieces, sub-domain functions,
// negative and zero weights, with and without a seed.
BOOST_AUTO_TEST_CASE(matches_brute_force_on_random_problems) {
  std::mt19937 rng(20240806);
  int checked = 0, failures = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    int dims = std::uniform_int_distribution<int>(1, 3)(rng);
    int total = std::uniform_int_distribution<int>(20, 6000)(rng);
    IvPDomain dom = ivptest::randomDomain(rng, dims, total);
    int nfun = std::uniform_int_distribution<int>(1, trial % 10 == 0 ? 20 : 6)(rng);
    bool ties = trial % 7 == 0;
    std::vector<std::unique_ptr<IvPFunction>> fs;
    IvPProblem prob(dom);
    std::vector<const IvPFunction*> view;
    for (int i = 0; i < nfun; ++i) {
      int pieces = std::uniform_int_distribution<int>(1, trial % 5 == 0 ? 5000 : 300)(rng);
      bool uniform = std::uniform_int_distribution<int>(0, 1)(rng) == 0;
      fs.emplace_back(ivptest::randomFunction(rng, dom, pieces, uniform, ties));
      int wsel = std::uniform_int_distribution<int>(0, 9)(rng);
      fs.back()->setPWT(wsel == 0   ? 0.0
                        : wsel == 1 ? -25.0
                                    : std::uniform_real_distribution<double>(1, 200)(rng));
      BOOST_REQUIRE(prob.addOF(fs.back().get()));
      view.push_back(fs.back().get());
    }
    if (trial % 2 == 0) {
      std::vector<double> seed;
      for (unsigned int d = 0; d < dom.size(); ++d)
        seed.push_back(
            dom.getVal(d, std::uniform_int_distribution<int>(0, dom.getVarPoints(d) - 1)(rng)));
      prob.setSeed(seed);
    }
    prob.solve();  // may report missing variables; the value is still the optimum
    BruteForceResult brute;
    std::string err;
    BOOST_REQUIRE_MESSAGE(bruteForceSolve(dom, view, brute, err), err);
    // The decision itself must attain the reported value...
    std::vector<double> native;
    for (unsigned int d = 0; d < dom.size(); ++d)
      native.push_back(prob.getResult(dom.getVarName(d)));
    double at = 0;
    for (const IvPFunction* f : view) {
      if (f->getPWT() == 0) continue;
      std::vector<double> fp;
      for (unsigned int v = 0; v < f->getDomain().size(); ++v)
        fp.push_back(native[dom.getIndex(f->getDomain().getVarName(v))]);
      double fv = 0;
      BOOST_REQUIRE(f->evalPoint(fp, fv));
      at += f->getPWT() * fv;
    }
    // ...and the value must be the brute-force maximum.
    bool ok = closeRel(prob.getResultVal(), brute.value) && closeRel(at, brute.value);
    if (!ok && ++failures < 5)
      BOOST_ERROR("trial " << trial << ": solver " << prob.getResultVal() << " at-point " << at
                           << " brute " << brute.value);
    ++checked;
  }
  BOOST_CHECK_EQUAL(failures, 0);
  BOOST_CHECK_EQUAL(checked, 3000);
}

// Wide domains take the search's generic paths (no fixed-size scratch arrays).
BOOST_AUTO_TEST_CASE(many_variables) {
  std::mt19937 rng(11);
  IvPDomain dom;
  for (int d = 0; d < 17; ++d) dom.addDomain("v" + std::to_string(d), 0, 1, 2);
  std::vector<std::unique_ptr<IvPFunction>> fs;
  std::vector<const IvPFunction*> view;
  IvPProblem prob(dom);
  for (int i = 0; i < 3; ++i) {
    fs.emplace_back(new IvPFunction(ivptest::randomPDMap(rng, dom, 200, i == 0, false)));
    fs.back()->setPWT(10 + i);
    BOOST_REQUIRE(prob.addOF(fs.back().get()));
    view.push_back(fs.back().get());
  }
  BOOST_REQUIRE(prob.solve());
  BruteForceResult brute;
  std::string err;
  BOOST_REQUIRE(bruteForceSolve(dom, view, brute, err));
  BOOST_CHECK(closeRel(prob.getResultVal(), brute.value));
}

// Huge variables must not overflow the index arithmetic.
BOOST_AUTO_TEST_CASE(huge_variable) {
  IvPDomain dom;
  BOOST_REQUIRE(dom.addDomain("t", 0, 1, 2147483647u));
  BOOST_CHECK(!IvPDomain().addDomain("t", 0, 1, 2147483648u));
  auto* map = new PDMap(dom);
  IvPBox a(1), b(1);
  a.setPTS(0, 0, 1000000000);
  a.setWT(0, 1e-6);
  b.setPTS(0, 1000000001, 2147483646);
  b.setWT(0, -1e-6);
  b.setWT(1, 2000.000002);
  map->addBox(a);
  map->addBox(b);
  map->updateGrid();
  std::unique_ptr<IvPFunction> f(new IvPFunction(map));
  IvPProblem p(dom);
  BOOST_REQUIRE(p.addOF(f.get()));
  BOOST_REQUIRE(p.solve());
  BOOST_CHECK_EQUAL(p.getResultIndices()[0], 1000000001);
}
