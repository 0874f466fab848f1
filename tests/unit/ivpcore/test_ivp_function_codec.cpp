#include <boost/test/unit_test.hpp>
#include <cmath>
#include <memory>
#include <random>

#include "IvPDomainCodec.h"
#include "IvPFunctionCodec.h"
#include "IvPFunctionPackets.h"
#include "RandomIvPFunctions.h"

namespace {

// A two-piece speed function like the ones the helm posts.
std::unique_ptr<IvPFunction> speedFunction() {
  IvPDomain d;
  d.addDomain("speed", 0, 4, 41);
  auto* map = new PDMap(d);
  IvPBox a(1), b(1);
  a.setPTS(0, 0, 19);
  a.setWT(0, 2.5);
  a.setWT(1, 100);
  b.setPTS(0, 20, 40);
  b.setWT(0, -0.30994);
  b.setWT(1, 1e-6);
  map->addBox(a);
  map->addBox(b);
  auto f = std::make_unique<IvPFunction>(map);
  f->setPWT(100);
  f->setContextStr("7:const_speed");
  return f;
}

bool sameDomainVars(const IvPDomain& a, const IvPDomain& b) {
  if (a.size() != b.size()) return false;
  for (unsigned int i = 0; i < a.size(); ++i)
    if (!a.sameVar(i, b, i)) return false;
  return true;
}

}  // namespace

BOOST_AUTO_TEST_CASE(golden_text_in_the_originals_form) {
  BOOST_CHECK_EQUAL(IvPFunctionToString(*speedFunction()),
                    "H,13,7:const_speed,1,2,1,100,D,speed;0;4;41,G,40,F,"
                    "0,19,2.5,100.,20,40,-0.3099,0.0000");
}

BOOST_AUTO_TEST_CASE(coefficients_and_weights_are_written_as_the_original_does) {
  auto f = speedFunction();
  const double cases[][2] = {{0, 0}, {-1e-7, 0}, {5, 0}, {-12.5, 0}, {0.30996, 0}};
  const char* expect[] = {"0", "-0.0000", "5.", "-12.5", "0.31"};
  for (int i = 0; i < 5; ++i) {
    f->getPDMap()->editBox(0).setWT(0, cases[i][0]);
    const std::string text = IvPFunctionToString(*f);
    BOOST_CHECK_MESSAGE(text.find(",0,19," + std::string(expect[i]) + ",") != std::string::npos,
                        text);
  }
  f->setPWT(0.2003912);
  BOOST_CHECK(IvPFunctionToString(*f).find(",1,0.20039,D,") != std::string::npos);
  f->setPWT(150);
  BOOST_CHECK(IvPFunctionToString(*f).find(",1,150,D,") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(decoding_reads_the_pieces_and_tiny_values_stay_tiny) {
  std::string err;
  std::unique_ptr<IvPFunction> g(StringToIvPFunction(IvPFunctionToString(*speedFunction()), err));
  BOOST_REQUIRE_MESSAGE(g, err);
  BOOST_CHECK_EQUAL(g->getContextStr(), "7:const_speed");
  BOOST_CHECK_EQUAL(g->getPWT(), 100);
  BOOST_REQUIRE_EQUAL(g->size(), 2);
  double v = 0;
  BOOST_REQUIRE(g->evalPoint({1.0}, v));  // index 10
  BOOST_CHECK_CLOSE(v, 125, 1e-9);
  BOOST_REQUIRE(g->evalPoint({3.0}, v));  // index 30: -0.3099 * 30 + a "0.0000"
  BOOST_CHECK_SMALL(v + 9.297, 1e-4);
  BOOST_CHECK(g->getPDMap()->bx(1).wt(1) > 0);
  BOOST_CHECK(g->getPDMap()->bx(1).wt(1) < 5e-5);
  BOOST_CHECK(g->getPDMap()->getIndex());
}

BOOST_AUTO_TEST_CASE(random_functions_round_trip_as_text_and_within_rounding_as_values) {
  std::mt19937 rng(3);
  for (int i = 0; i < 200; ++i) {
    IvPDomain dom = ivptest::randomDomain(rng, 1 + i % 3, 500);
    std::unique_ptr<IvPFunction> f(ivptest::randomFunction(rng, dom, 1 + i * 3, i % 2, false));
    f->setPWT(std::uniform_real_distribution<double>(0, 300)(rng));
    f->setContextStr(std::to_string(i) + ":bhv,with,commas");
    const std::string text = IvPFunctionToString(*f);
    std::string err;
    std::unique_ptr<IvPFunction> g(StringToIvPFunction(text, err));
    BOOST_REQUIRE_MESSAGE(g, err);
    BOOST_CHECK(sameDomainVars(g->getDomain(), f->getDomain()));
    BOOST_CHECK_SMALL(g->getPWT() - f->getPWT(), 5.1e-6);
    BOOST_CHECK_EQUAL(g->getContextStr(), f->getContextStr());
    BOOST_REQUIRE_EQUAL(g->size(), f->size());
    for (int p = 0; p < f->size(); ++p) {
      const IvPBox& a = f->getPDMap()->bx(p);
      const IvPBox& b = g->getPDMap()->bx(p);
      for (int d = 0; d < a.getDim(); ++d) {
        BOOST_CHECK_EQUAL(a.pt(d, 0), b.pt(d, 0));
        BOOST_CHECK_EQUAL(a.pt(d, 1), b.pt(d, 1));
      }
      for (int w = 0; w <= a.getDim(); ++w) BOOST_CHECK_SMALL(a.wt(w) - b.wt(w), 5.1e-5);
    }
    BOOST_CHECK_EQUAL(IvPFunctionToString(*g), text);
  }
}

BOOST_AUTO_TEST_CASE(a_grid_element_other_than_the_whole_domain_is_kept) {
  const std::string text =
      "H,10,9:avd_ob_1,2,1,1,17.5,D,course;0;2;3:speed;0;4;21,G,2,8,F,"
      "0,2,0,20,0,-0.5,74.2516";
  std::string err;
  std::unique_ptr<IvPFunction> g(StringToIvPFunction(text, err));
  BOOST_REQUIRE_MESSAGE(g, err);
  BOOST_CHECK_EQUAL(g->getPDMap()->getGridElement().size(), 2u);
  BOOST_CHECK_EQUAL(IvPFunctionToString(*g), text);
  std::unique_ptr<IvPFunction> copy(g->copy());
  BOOST_CHECK_EQUAL(IvPFunctionToString(*copy), text);
}

BOOST_AUTO_TEST_CASE(bad_text_gives_errors) {
  const std::string good = "H,1,x,1,1,1,100,D,x;0;1;2,G,1,F,0,1,0,5";
  std::string err;
  std::unique_ptr<IvPFunction> ok(StringToIvPFunction(good, err));
  BOOST_REQUIRE_MESSAGE(ok, err);
  const char* bad[] = {
      "",
      "ivpf1|pwt=1|ctx=|dom=x,0,1,2|pcs=0",
      "H,99,x,1,1,1,100,D,x;0;1;2,G,1,F,0,1,0,5",  // context longer than the text
      "H,x,x,1,1,1,100,D,x;0;1;2,G,1,F,0,1,0,5",
      "H,1,x,2,1,1,100,D,x;0;1;2,G,1,F,0,1,0,5",  // dimension and domain disagree
      "H,1,x,1,1,0,100,D,x;0;1;2,G,1,F,0,1,0,5",  // degree 0
      "H,1,x,1,1,1,p,D,x;0;1;2,G,1,F,0,1,0,5",
      "H,1,x,1,1,1,100,E,x;0;1;2,G,1,F,0,1,0,5",
      "H,1,x,1,1,1,100,D,x;1;0;2,G,1,F,0,1,0,5",
      "H,1,x,1,1,1,100,D,x;0;1;2.5,G,1,F,0,1,0,5",
      "H,1,x,1,1,1,100,D,x;0;1,G,1,F,0,1,0,5",
      "H,1,x,1,1,1,100,D,x;0;1;2,G,2,F,0,1,0,5",  // grid element outside the domain
      "H,1,x,1,1,1,100,D,x;0;1;2,G,1,F,0,1,0",
      "H,1,x,1,2,1,100,D,x;0;1;2,G,1,F,0,1,0,5",
      "H,1,x,1,1,1,100,D,x;0;1;2,G,1,F,0,2,0,5",
      "H,1,x,1,1,1,100,D,x;0;1;2,G,1,F,1,0,0,5",
      "H,1,x,1,1,1,100,D,x;0;1;2,G,1,F,0,1,0,nan",
      "H,1,x,1,-1,1,100,D,x;0;1;2,G,1,F",
      "H,1,x,1,1,1,100,D,x;0;1;4000000000,G,1,F,0,1,0,5",
  };
  for (const char* text : bad) {
    std::unique_ptr<IvPFunction> f(StringToIvPFunction(text, err));
    BOOST_CHECK_MESSAGE(!f, text);
    BOOST_CHECK_MESSAGE(!err.empty(), text);
  }
}

BOOST_AUTO_TEST_CASE(short_text_is_one_packet) {
  const std::string text = IvPFunctionToString(*speedFunction());
  const auto packets = IvPFunctionPackets(text, "const_speed^7");
  BOOST_REQUIRE_EQUAL(packets.size(), 1u);
  BOOST_CHECK_EQUAL(packets[0], "P,const_speed^7,1,1," + text);
}

BOOST_AUTO_TEST_CASE(long_text_is_cut_at_the_originals_size) {
  const std::string id = "avdcol_ben^634";  // 14 characters: 1936 per packet
  const std::string text(2 * 1936 + 5, 'x');
  const auto packets = IvPFunctionPackets(text, id);
  BOOST_REQUIRE_EQUAL(packets.size(), 3u);
  BOOST_CHECK_EQUAL(packets[0].size(), std::string("P,avdcol_ben^634,3,1,").size() + 1936);
  BOOST_CHECK_EQUAL(packets[2], "P,avdcol_ben^634,3,3,xxxxx");
  // A text that fills its packets exactly is followed by an empty one, as the original's.
  const auto exact = IvPFunctionPackets(std::string(2 * 1936, 'y'), id);
  BOOST_REQUIRE_EQUAL(exact.size(), 3u);
  BOOST_CHECK_EQUAL(exact[2], "P,avdcol_ben^634,3,3,");
}

BOOST_AUTO_TEST_CASE(joiner_reassembles_interleaved_and_repeated_packets) {
  std::string a, b;
  for (int i = 0; i < 5000; ++i) a += std::to_string(i) + ",";
  for (int i = 0; i < 3000; ++i) b += std::to_string(-i) + ",";
  const auto pa = IvPFunctionPackets(a, "one^1");
  const auto pb = IvPFunctionPackets(b, "two^1");
  BOOST_REQUIRE_GT(pa.size(), 2u);
  IvPFunctionPacketJoiner joiner;
  std::string id, encoded, err;
  // b's packets in reverse order, a's in order with its first packet repeated, interleaved.
  std::vector<std::string> order;
  for (size_t i = 0; i < std::max(pa.size(), pb.size()); ++i) {
    if (i < pa.size()) order.push_back(pa[i]);
    if (i == 1) order.push_back(pa[0]);
    if (i < pb.size()) order.push_back(pb[pb.size() - 1 - i]);
  }
  std::vector<std::pair<std::string, std::string>> done;
  for (const auto& p : order) {
    if (joiner.add(p, id, encoded, err)) done.emplace_back(id, encoded);
    BOOST_CHECK_MESSAGE(err.empty(), err);
  }
  BOOST_REQUIRE_EQUAL(done.size(), 2u);
  for (const auto& [got_id, got] : done) BOOST_CHECK_EQUAL(got, got_id == "one^1" ? a : b);
  BOOST_CHECK_EQUAL(joiner.pending(), 0u);

  for (const char* bad :
       {"", "P", "Q,x^1,1,1,H", "P,x^1,0,1,H", "P,x^1,2,3,H", "P,,1,1,H", "P,x^1,a,1,H"}) {
    BOOST_CHECK_MESSAGE(!joiner.add(bad, id, encoded, err), bad);
    BOOST_CHECK_MESSAGE(!err.empty(), bad);
  }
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
  f->setContextStr("3:bhv");
  const std::string good = IvPFunctionToString(*f);
  const std::string alphabet = "0123456789,;:.-+eHDGFP ";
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
}
