#include <boost/test/unit_test.hpp>
#include <cmath>
#include <memory>

#include "AOF_Gaussian.h"
#include "AOF_Linear.h"
#include "OF_Reflector.h"

namespace {

IvPDomain gaussDomain() {
  IvPDomain d;
  d.addDomain("x", -250, 250, 501);
  d.addDomain("y", -250, 250, 501);
  return d;
}

// The Gaussian of Figure 34, used by every table in ch. 11-12.
struct Fig34 : AOF_Gaussian {
  Fig34() : AOF_Gaussian(gaussDomain()) {
    setParam("xcent", 50);
    setParam("ycent", -150);
    setParam("sigma", 32.4);
    setParam("range", 150);
  }
};

IvPDomain smallDomain() {
  IvPDomain d;
  d.addDomain("x", 0, 30, 31);
  d.addDomain("y", -50, 50, 21);
  return d;
}

struct Errors {
  double worst = 0, avg = 0;
};

// Compares the function with the AOF at every point of the domain.
Errors errors(IvPFunction* f, AOF& aof) {
  Errors e;
  const IvPDomain d = aof.getDomain();
  double n = 0;
  for (unsigned int i = 0; i < d.getVarPoints(0); ++i)
    for (unsigned int j = 0; j < d.getVarPoints(1); ++j) {
      double v = 0;
      BOOST_REQUIRE(f->evalIndexPoint({static_cast<int>(i), static_cast<int>(j)}, v));
      double err = std::fabs(v - aof.evalPoint({d.getVal(0, i), d.getVal(1, j)}));
      e.worst = std::max(e.worst, err);
      e.avg += err;
      n += 1;
    }
  e.avg /= n;
  return e;
}

void requireCoverage(const IvPFunction* f) {
  std::string why;
  BOOST_REQUIRE(f);
  BOOST_CHECK_MESSAGE(f->getPDMap()->checkCoverage(why), why);
}

}  // namespace

// Listing 11.6.
BOOST_AUTO_TEST_CASE(basic_use) {
  Fig34 aof;
  OF_Reflector reflector(&aof);
  int amt_created = reflector.create(1000);
  BOOST_CHECK_EQUAL(amt_created, 960);
  std::unique_ptr<IvPFunction> ipf(reflector.extractIvPFunction());
  requireCoverage(ipf.get());
  BOOST_CHECK_EQUAL(ipf->size(), 960);
  BOOST_CHECK(reflector.extractIvPFunction() == nullptr);  // already handed over
}

BOOST_AUTO_TEST_CASE(error_falls_as_pieces_grow) {
  Fig34 aof;
  Errors last{1e9, 1e9};
  for (int pieces : {25, 100, 625, 2500, 10000}) {
    OF_Reflector r(&aof);
    r.create(pieces);
    std::unique_ptr<IvPFunction> f(r.extractIvPFunction());
    requireCoverage(f.get());
    Errors e = errors(f.get(), aof);
    BOOST_TEST_MESSAGE("pieces " << f->size() << " worst " << e.worst << " avg " << e.avg);
    BOOST_CHECK_LT(e.avg, last.avg);
    BOOST_CHECK_LT(e.worst, last.worst);
    last = e;
  }
  BOOST_CHECK_LT(last.worst, 1.0);
}

BOOST_AUTO_TEST_CASE(linear_aof_is_exact_with_one_piece) {
  AOF_Linear aof(smallDomain());
  aof.setParam("mcoeff", 2.5);
  aof.setParam("ncoeff", -0.5);
  aof.setParam("bscalar", 10);
  OF_Reflector r(&aof);
  BOOST_CHECK_EQUAL(r.create(), 1);  // no piece request: one piece
  std::unique_ptr<IvPFunction> f(r.extractIvPFunction());
  BOOST_REQUIRE(f);
  for (double x : {0.0, 7.0, 30.0})
    for (double y : {-50.0, 0.0, 35.0}) {
      double v = 0;
      BOOST_REQUIRE(f->evalPoint({x, y}, v));
      BOOST_CHECK_CLOSE(v, 2.5 * x - 0.5 * y + 10, 1e-9);
    }
}

BOOST_AUTO_TEST_CASE(explicit_uniform_piece) {
  AOF_Linear aof(smallDomain());
  OF_Reflector r(&aof);
  BOOST_REQUIRE(r.setParam("uniform_piece", "discrete @ x:5,y:5"));
  BOOST_CHECK_EQUAL(r.create(), 35);
  OF_Reflector s(&aof);
  BOOST_REQUIRE(s.setParam("uniform_piece", "native @ x:6,y:20"));
  BOOST_CHECK_EQUAL(s.create(1000), 36);  // the explicit shape wins over a count
  OF_Reflector t(&aof);
  BOOST_CHECK_NE(t.create(36), 36);
  for (int n = 35; n <= 39; ++n) {
    OF_Reflector u(&aof);
    BOOST_CHECK_EQUAL(u.create(n), 35);
  }
}

// Listing 12.2 and Figure 37.
BOOST_AUTO_TEST_CASE(directed_refinement) {
  AOF_Gaussian aof(smallDomain());
  aof.setParam("xcent", 15);
  aof.setParam("sigma", 8);
  OF_Reflector reflector(&aof);
  BOOST_REQUIRE(reflector.setParam("uniform_piece", "discrete @ x:5,y:5"));
  BOOST_REQUIRE(reflector.setParam("refine_region", "native @ x:10:24,y:-25:20"));
  BOOST_REQUIRE(reflector.setParam("refine_piece", "discrete @ x:2,y:2"));
  int n = reflector.create();
  std::unique_ptr<IvPFunction> f(reflector.extractIvPFunction());
  requireCoverage(f.get());
  BOOST_CHECK_EQUAL(n, f->size());
  // Inside the region every piece is at most 2x2; outside, at most 5x5.
  int inside = 0;
  for (const IvPBox& b : f->getPDMap()->boxes()) {
    bool in = b.pt(0, 0) >= 10 && b.pt(0, 1) <= 24 && b.pt(1, 0) >= 5 && b.pt(1, 1) <= 14;
    bool out = b.pt(0, 1) < 10 || b.pt(0, 0) > 24 || b.pt(1, 1) < 5 || b.pt(1, 0) > 14;
    BOOST_CHECK(in || out);
    if (in) {
      ++inside;
      BOOST_CHECK_LE(b.extent(0), 2);
      BOOST_CHECK_LE(b.extent(1), 2);
    }
  }
  BOOST_CHECK_EQUAL(inside, 8 * 5);
}

BOOST_AUTO_TEST_CASE(refine_point_isolates_a_point) {
  AOF_Linear aof(smallDomain());
  OF_Reflector r(&aof);
  BOOST_REQUIRE(r.setParam("uniform_piece", "discrete @ x:5,y:5"));
  BOOST_REQUIRE(r.setParam("refine_point", "native @ x:22,y:10"));
  r.create();
  std::unique_ptr<IvPFunction> f(r.extractIvPFunction());
  requireCoverage(f.get());
  int p[2] = {22, 12};
  int i = f->getPDMap()->findPiece(p);
  BOOST_REQUIRE_GE(i, 0);
  BOOST_CHECK(f->getPDMap()->bx(i).isPoint());
}

BOOST_AUTO_TEST_CASE(smart_refinement) {
  Fig34 aof;
  OF_Reflector r(&aof);
  BOOST_CHECK(r.setParam("uniform_amount", 25));
  BOOST_CHECK(r.setParam("smart_amount", 200));
  BOOST_CHECK_EQUAL(r.create(), 225);
  std::unique_ptr<IvPFunction> smart(r.extractIvPFunction());
  requireCoverage(smart.get());

  OF_Reflector u(&aof);
  u.create(625);
  std::unique_ptr<IvPFunction> uniform(u.extractIvPFunction());
  // The guide's claim for Figure 42: fewer pieces and more accurate than 625 uniform ones.
  Errors es = errors(smart.get(), aof), eu = errors(uniform.get(), aof);
  BOOST_CHECK_LT(es.worst, eu.worst);

  OF_Reflector p(&aof);
  p.setParam("smart_percent", 75);
  BOOST_CHECK_EQUAL(p.create(100), 175);  // Table 9, case 10

  OF_Reflector t(&aof);
  BOOST_CHECK_EQUAL(t.create(1000, 400, 1e9), 960);  // threshold met at once: no refinement
  OF_Reflector c(&aof);
  c.setParam("uniform_amount", 1000);
  c.setParam("smart_amount", 400);
  c.setParam("smart_thresh", 0.5);
  OF_Reflector d(&aof);
  int nc = c.create(), nd = d.create(1000, 400, 0.5);
  BOOST_CHECK_EQUAL(nc, nd);
  BOOST_CHECK_LE(nd, 1360);
  BOOST_CHECK_GT(nd, 960);
}

BOOST_AUTO_TEST_CASE(auto_peak_finds_the_maximum) {
  Fig34 aof;
  OF_Reflector reflector(&aof);
  BOOST_REQUIRE(reflector.setParam("auto_peak", "true"));
  reflector.create(1000);
  std::unique_ptr<IvPFunction> f(reflector.extractIvPFunction());
  requireCoverage(f.get());
  int best = 0;
  for (int i = 1; i < f->size(); ++i)
    if (f->getPDMap()->bx(i).maxVal() > f->getPDMap()->bx(best).maxVal()) best = i;
  const IvPBox& top = f->getPDMap()->bx(best);
  BOOST_CHECK(top.isPoint());
  BOOST_CHECK_EQUAL(f->getDomain().getVal(0, top.pt(0, 0)), 50);
  BOOST_CHECK_EQUAL(f->getDomain().getVal(1, top.pt(1, 0)), -150);
  BOOST_CHECK_CLOSE(top.maxVal(), 150, 1e-9);

  OF_Reflector limited(&aof);
  limited.setParam("auto_peak", "true");
  limited.setParam("auto_peak_max_pcs", 3);
  BOOST_CHECK_EQUAL(limited.create(1000), 960 + 3);
}

BOOST_AUTO_TEST_CASE(strict_range_keeps_values_in_the_sampled_range) {
  Fig34 aof;
  for (const char* strict : {"true", "false"}) {
    OF_Reflector r(&aof);
    BOOST_REQUIRE(r.setParam("strict_range", strict));
    r.create(100);
    std::unique_ptr<IvPFunction> f(r.extractIvPFunction());
    BOOST_REQUIRE(f);
    if (std::string(strict) == "true") {
      BOOST_CHECK_LE(f->getPDMap()->getMaxWT(), 150 + 1e-9);
      BOOST_CHECK_GE(f->getPDMap()->getMinWT(), -1e-9);
    }
  }
}

BOOST_AUTO_TEST_CASE(bad_configuration_is_fatal) {
  AOF_Linear aof(smallDomain());
  const std::pair<const char*, const char*> bad[] = {
      {"uniform_piece", "discrete @ z:5"},
      {"refine_region", "native @ x:100:200"},
      {"refine_piece", "discrete @ x:2,y:2"},  // no region before it
      {"refine_point", "discrete @ x:2"},
      {"strict_range", "maybe"},
      {"auto_peak", "yes"},
      {"smart_amount", "-3"},
      {"smart_percent", "1.5"},
      {"smart_thresh", "-1"},
      {"uniform_amount", "0"},
      {"uniform_amount", "lots"},
      {"no_such_param", "1"}};
  for (const auto& [param, value] : bad) {
    OF_Reflector r(&aof);
    BOOST_CHECK_MESSAGE(!r.setParam(param, value), param << " = " << value);
    BOOST_CHECK(!r.stateOK());
    BOOST_CHECK(!r.getWarnings().empty());
    BOOST_CHECK_EQUAL(r.create(10), 0);
    BOOST_CHECK(r.extractIvPFunction() == nullptr);
  }
  OF_Reflector n(&aof);
  BOOST_CHECK(!n.setParam("uniform_piece", 5.0));
  OF_Reflector none(nullptr);
  BOOST_CHECK(!none.stateOK());
  BOOST_CHECK_EQUAL(none.create(10), 0);
  AOF_Linear empty{IvPDomain()};
  OF_Reflector e(&empty);
  BOOST_CHECK_EQUAL(e.create(10), 0);
  OF_Reflector never(&aof);
  BOOST_CHECK(never.extractIvPFunction() == nullptr);  // create() was not called
}

BOOST_AUTO_TEST_CASE(non_finite_aof_values_are_fatal) {
  struct NaNAOF : AOF {
    NaNAOF() : AOF(smallDomain()) {}
    double evalPoint(std::vector<double> p) override { return p[0] > 20 ? std::nan("") : 1.0; }
  } aof;
  OF_Reflector r(&aof);
  BOOST_CHECK_EQUAL(r.create(10), 0);
  BOOST_CHECK(!r.stateOK());
  BOOST_CHECK(r.extractIvPFunction() == nullptr);
}

BOOST_AUTO_TEST_CASE(three_dimensions) {
  IvPDomain d;
  d.addDomain("x", 0, 20, 21);
  d.addDomain("y", 0, 20, 21);
  d.addDomain("z", 0, 9, 10);
  struct Bowl : AOF {
    explicit Bowl(IvPDomain dom) : AOF(dom) {}
    double evalPoint(std::vector<double> p) override {
      return 100 - (p[0] - 7) * (p[0] - 7) - (p[1] - 12) * (p[1] - 12) -
             3 * (p[2] - 4) * (p[2] - 4);
    }
  } aof(d);
  OF_Reflector r(&aof);
  r.setParam("auto_peak", "true");
  BOOST_CHECK_GT(r.create(200), 0);
  std::unique_ptr<IvPFunction> f(r.extractIvPFunction());
  requireCoverage(f.get());
  double v = 0;
  BOOST_REQUIRE(f->evalPoint({7, 12, 4}, v));
  BOOST_CHECK_CLOSE(v, 100, 1e-9);
}

BOOST_AUTO_TEST_CASE(queued_refinements_and_repeatable_builds) {
  Fig34 aof;
  auto build = [&] {
    OF_Reflector r(&aof);
    r.setParam("uniform_piece", "discrete @ x:50,y:50");
    r.setParam("refine_region", "native @ x:-50:150,y:-250:-50");
    r.setParam("refine_piece", "discrete @ x:10,y:10");
    r.setParam("refine_region", "native @ x:30:70,y:-170:-130");  // a second, nested pair
    r.setParam("refine_piece", "discrete @ x:2,y:2");
    r.setParam("smart_amount", 50);
    r.setParam("auto_peak", "true");
    r.create();
    return std::unique_ptr<IvPFunction>(r.extractIvPFunction());
  };
  std::unique_ptr<IvPFunction> a = build(), b = build();
  requireCoverage(a.get());
  BOOST_REQUIRE_EQUAL(a->size(), b->size());
  for (int i = 0; i < a->size(); ++i) BOOST_CHECK(a->getPDMap()->bx(i) == b->getPDMap()->bx(i));
  // Inside the inner region no piece is wider than 2 points.
  for (const IvPBox& box : a->getPDMap()->boxes())
    if (box.pt(0, 0) >= 280 && box.pt(0, 1) <= 320 && box.pt(1, 0) >= 80 && box.pt(1, 1) <= 120) {
      BOOST_CHECK_LE(box.extent(0), 2);
      BOOST_CHECK_LE(box.extent(1), 2);
    }
}
