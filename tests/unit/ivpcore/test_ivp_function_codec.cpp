#include <boost/test/unit_test.hpp>
#include <memory>
#include <random>

#include "IvPDomainCodec.h"
#include "IvPFunctionCodec.h"
#include "RandomIvPFunctions.h"

BOOST_AUTO_TEST_CASE(golden_text) {
  IvPDomain d;
  d.addDomain("speed", 0, 4, 41);
  auto* map = new PDMap(d);
  IvPBox a(1), b(1);
  a.setPTS(0, 0, 19);
  a.setWT(0, 0.5);
  b.setPTS(0, 20, 40);
  b.setWT(0, -0.25);
  b.setWT(1, 15);
  map->addBox(a);
  map->addBox(b);
  IvPFunction f(map);
  f.setPWT(100);
  f.setContextStr("a|b%");
  BOOST_CHECK_EQUAL(IvPFunctionToString(f),
                    "ivpf1|pwt=100|ctx=a%7Cb%25|dom=speed,0,4,41|pcs=2|0,19;0.5,0|20,40;-0.25,15");
}

BOOST_AUTO_TEST_CASE(random_round_trips) {
  std::mt19937 rng(3);
  for (int i = 0; i < 200; ++i) {
    IvPDomain dom = ivptest::randomDomain(rng, 1 + i % 3, 500);
    if (i % 4 == 0) dom.setVarOptional(dom.getVarName(0), true);
    std::unique_ptr<IvPFunction> f(ivptest::randomFunction(rng, dom, 1 + i * 3, i % 2, false));
    f->setPWT(std::uniform_real_distribution<double>(-10, 300)(rng));
    f->setContextStr("bhv_" + std::to_string(i) + (i % 5 == 0 ? "\n|%" : ""));
    std::string text = IvPFunctionToString(*f);
    std::string err;
    std::unique_ptr<IvPFunction> g(StringToIvPFunction(text, err));
    BOOST_REQUIRE_MESSAGE(g, err);
    BOOST_CHECK(g->getDomain() == f->getDomain());
    BOOST_CHECK_EQUAL(g->getPWT(), f->getPWT());
    BOOST_CHECK_EQUAL(g->getContextStr(), f->getContextStr());
    BOOST_REQUIRE_EQUAL(g->size(), f->size());
    for (int p = 0; p < f->size(); ++p) BOOST_CHECK(g->getPDMap()->bx(p) == f->getPDMap()->bx(p));
    BOOST_CHECK_EQUAL(IvPFunctionToString(*g), text);
  }
}

BOOST_AUTO_TEST_CASE(bad_text_gives_errors) {
  const char* bad[] = {
      "",
      "ivpf2|pwt=1|ctx=|dom=x,0,1,2|pcs=0",
      "ivpf1|pwt=x|ctx=|dom=x,0,1,2|pcs=0",
      "ivpf1|pwt=1|ctx=%G0|dom=x,0,1,2|pcs=0",
      "ivpf1|pwt=1|ctx=%4|dom=x,0,1,2|pcs=0",
      "ivpf1|pwt=1|ctx=|dom=|pcs=0",
      "ivpf1|pwt=1|ctx=|dom=x,1,0,2|pcs=0",
      "ivpf1|pwt=1|ctx=|dom=x,0,1,2.5|pcs=0",
      "ivpf1|pwt=1|ctx=|dom=x,0,1,2|pcs=2|0,1;0,0",
      "ivpf1|pwt=1|ctx=|dom=x,0,1,2|pcs=1|0,1",
      "ivpf1|pwt=1|ctx=|dom=x,0,1,2|pcs=1|0,2;0,0",
      "ivpf1|pwt=1|ctx=|dom=x,0,1,2|pcs=1|1,0;0,0",
      "ivpf1|pwt=1|ctx=|dom=x,0,1,2|pcs=1|0,1;0",
      "ivpf1|pwt=1|ctx=|dom=x,0,1,2|pcs=1|0,1;0,nan",
      "ivpf1|pwt=1|dom=x,0,1,2|ctx=|pcs=0",
      "ivpf1|pwt=1|ctx=|dom=x,0,1,2|pcs=-1",
  };
  for (const char* text : bad) {
    std::string err;
    std::unique_ptr<IvPFunction> f(StringToIvPFunction(text, err));
    BOOST_CHECK_MESSAGE(!f, text);
    BOOST_CHECK_MESSAGE(!err.empty(), text);
  }
  std::string err;
  std::unique_ptr<IvPFunction> ok(
      StringToIvPFunction("ivpf1|pwt=1|ctx=|dom=x,0,1,2|pcs=1|0,1;0,5", err));
  BOOST_CHECK(ok);
}

BOOST_AUTO_TEST_CASE(domain_text) {
  IvPDomain d;
  d.addDomain("course", 0, 359, 360);
  d.addDomain("speed", 0, 0.3, 4, true);
  BOOST_CHECK_EQUAL(IvPDomainToString(d), "course,0,359,360:speed,0,0.3,4,opt");
  IvPDomain back;
  std::string err;
  BOOST_CHECK(StringToIvPDomain(IvPDomainToString(d), back, err));
  BOOST_CHECK(back == d);
  BOOST_CHECK(!StringToIvPDomain("course,0,359", back, err));
  BOOST_CHECK_EQUAL(back.size(), 0u);
  BOOST_CHECK(!StringToIvPDomain("a,0,1,2:a,0,1,2", back, err));
  BOOST_CHECK(!StringToIvPDomain("a,0,1,2,maybe", back, err));
}

// Random corruptions of valid text must give a function or an error, never a crash.
BOOST_AUTO_TEST_CASE(mutated_text_never_crashes) {
  std::mt19937 rng(99);
  IvPDomain dom = ivptest::randomDomain(rng, 2, 200);
  std::unique_ptr<IvPFunction> f(ivptest::randomFunction(rng, dom, 20, false, false));
  const std::string good = IvPFunctionToString(*f);
  const std::string alphabet = "0123456789,;|:.-+e%=abcxyzipf \n";
  int decoded = 0;
  for (int i = 0; i < 5000; ++i) {
    std::string text = good;
    int edits = std::uniform_int_distribution<int>(1, 4)(rng);
    for (int e = 0; e < edits && !text.empty(); ++e) {
      size_t at = std::uniform_int_distribution<size_t>(0, text.size() - 1)(rng);
      char c = alphabet[std::uniform_int_distribution<size_t>(0, alphabet.size() - 1)(rng)];
      switch (std::uniform_int_distribution<int>(0, 2)(rng)) {
        case 0:
          text[at] = c;
          break;
        case 1:
          text.insert(text.begin() + at, c);
          break;
        default:
          text.erase(at, std::uniform_int_distribution<size_t>(1, 8)(rng));
          break;
      }
    }
    std::string err;
    std::unique_ptr<IvPFunction> g(StringToIvPFunction(text, err));
    if (g) {
      ++decoded;
      std::string why;
      BOOST_CHECK(g->getPDMap()->checkBounds(why));
    } else {
      BOOST_CHECK(!err.empty());
    }
  }
  BOOST_TEST_MESSAGE(decoded << " of 5000 mutations still decoded");
  std::string err;
  BOOST_CHECK(!StringToIvPFunction("ivpf1|pwt=1|ctx=|dom=x,0,1,4000000000|pcs=0", err));
}
