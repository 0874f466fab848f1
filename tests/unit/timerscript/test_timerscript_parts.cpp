// Event lines, random variables, time ranges and value expansion of uTimerScript (ch. 48).
#include <boost/test/unit_test.hpp>

#include "ScriptEvent.h"
#include "ScriptRandomVar.h"
#include "TimeRange.h"
#include "ValueExpansion.h"

namespace {
std::optional<std::string> fixed(const std::string& name) {
  if (name == "FOOBAR") return std::string("5");
  if (name == "APPLES") return std::string("3");
  if (name == "PEARS") return std::string("4");
  if (name == "WORD") return std::string("hello");
  return std::nullopt;
}
}  // namespace

BOOST_AUTO_TEST_CASE(event_lines_parse_as_the_guide_writes_them) {
  std::string why;
  auto e = ScriptEvent::parse("var=SBR_RANGE_REQUEST, val=\"name=archie\", time=25:35", why);
  BOOST_REQUIRE(e);
  BOOST_TEST(e->var == "SBR_RANGE_REQUEST");
  BOOST_TEST(e->value == "name=archie");
  BOOST_TEST(e->quoted);
  BOOST_TEST(e->time.low == 25.0);
  BOOST_TEST(e->time.high == 35.0);

  e = ScriptEvent::parse("VAR=DEPLOY, Val=true", why);  // keywords in any case, no time
  BOOST_REQUIRE(e);
  BOOST_TEST(e->var == "DEPLOY");
  BOOST_TEST(e->time.low == 0.0);

  e = ScriptEvent::parse("var=X, val=\"apples, pears\", Time=18, amt=3", why);
  BOOST_REQUIRE(e);
  BOOST_TEST(e->value == "apples, pears");
  BOOST_TEST(e->time.low == 18.0);
  BOOST_TEST(e->amount == 3);

  e = ScriptEvent::parse("var=DRIFT, val=\"$(ANG),{$(MAG)*0.2}\", time=0", why);
  BOOST_REQUIRE(e);
  BOOST_TEST(e->value == "$[ANG],{$[MAG]*0.2}");  // mission files write $(X)

  // White space around '#' goes, as the original posts Echo's bearing points.
  e = ScriptEvent::parse(
      "var=BEARING_POINT, val=\"name=B$[TCOUNT] # bearing_point=$[X],$[Y] # line_pct=100\", "
      "time=0:2",
      why);
  BOOST_REQUIRE(e);
  BOOST_TEST(e->value == "name=B$[TCOUNT]#bearing_point=$[X],$[Y]#line_pct=100");

  e = ScriptEvent::parse("quit", why);
  BOOST_REQUIRE(e);
  BOOST_TEST(e->quit);
  e = ScriptEvent::parse("quit, time=12", why);
  BOOST_REQUIRE(e);
  BOOST_TEST(e->time.low == 12.0);
}

BOOST_AUTO_TEST_CASE(bad_event_lines_say_what_was_expected) {
  std::string why;
  BOOST_TEST(!ScriptEvent::parse("var=X, val=1, time=-1", why));
  BOOST_TEST(why.find("time must be a number >= 0") != std::string::npos, why);
  BOOST_TEST(!ScriptEvent::parse("var=X, val=1, time=9:3", why));
  BOOST_TEST(!ScriptEvent::parse("val=1", why));
  BOOST_TEST(why.find("expected var=<MOOSVar>") != std::string::npos, why);
  BOOST_TEST(!ScriptEvent::parse("var=X, val=1, when=3", why));
  BOOST_TEST(why.find("unknown event field 'when=3'") != std::string::npos, why);
  BOOST_TEST(!ScriptEvent::parse("var=X, val=1, amt=0", why));
}

BOOST_AUTO_TEST_CASE(time_ranges_sample_inside_their_bounds) {
  auto r = TimeRange::parse("20:120");
  BOOST_REQUIRE(r);
  BOOST_TEST(r->isRange());
  BOOST_TEST(r->text() == "[20,120]");
  std::mt19937 rng(7);
  for (int i = 0; i < 200; ++i) {
    const double v = r->sample(rng);
    BOOST_TEST((v >= 20 && v <= 120));
  }
  BOOST_TEST(TimeRange::parse("0.25")->text() == "0.25");
  BOOST_TEST(!TimeRange::parse("abc"));
  BOOST_TEST(!TimeRange::parse("3:x"));
}

BOOST_AUTO_TEST_CASE(random_vars_uniform_snapped_and_gaussian) {
  std::string why;
  auto u = ScriptRandomVar::parse("varname=ANG, min=0, max=359, key=at_reset", why);
  BOOST_REQUIRE(u);
  BOOST_TEST(u->name() == "ANG");
  BOOST_TEST((u->key() == ScriptRandomVar::Key::AtReset));
  BOOST_TEST(u->typeText() == "uniform");
  std::mt19937 rng(1);
  auto s = ScriptRandomVar::parse("varname=R, min=0, max=50, key=at_post, snap=1", why);
  BOOST_REQUIRE(s);
  for (int i = 0; i < 100; ++i) {
    u->draw(rng);
    BOOST_TEST((u->value() >= 0 && u->value() <= 359));
    s->draw(rng);
    BOOST_TEST(s->valueText().find('.') == std::string::npos, s->valueText());
  }
  auto g = ScriptRandomVar::parse("varname=G, type=gaussian, mu=10, sigma=2, min=5, max=15", why);
  BOOST_REQUIRE(g);
  double sum = 0;
  for (int i = 0; i < 2000; ++i) {
    g->draw(rng);
    BOOST_TEST((g->value() >= 5 && g->value() <= 15));
    sum += g->value();
  }
  BOOST_TEST(sum / 2000 == 10.0, boost::test_tools::tolerance(0.02));
  BOOST_TEST(g->parameters() == "key=at_start, mu=10, sigma=2");

  BOOST_TEST(!ScriptRandomVar::parse("varname=A, min=0", why));
  BOOST_TEST(why.find("needs min= and max=") != std::string::npos, why);
  BOOST_TEST(!ScriptRandomVar::parse("varname=A, min=0, max=1, key=sometimes", why));
  BOOST_TEST(why.find("key must be at_start, at_reset or at_post") != std::string::npos, why);
  BOOST_TEST(!ScriptRandomVar::parse("varname=A, min=3, max=1", why));
}

BOOST_AUTO_TEST_CASE(arithmetic_groups_as_in_the_guide) {
  BOOST_TEST(expandScriptValue("{$[FOOBAR] * 0.5}", fixed) == "2.5");
  BOOST_TEST(expandScriptValue("{-2-$[FOOBAR]}", fixed) == "-7");
  BOOST_TEST(expandScriptValue("{$[APPLES] + {$[PEARS]}}", fixed) == "7");
  BOOST_TEST(expandScriptValue("{35 / {$[FOOBAR]-2}}", fixed) == "11.66667");
  BOOST_TEST(expandScriptValue("12,{$[FOOBAR]*-0.2}", fixed) == "12,-1");
  BOOST_TEST(expandScriptValue("{${FOOBAR}*2}", fixed) == "10");
  // A string macro counts as zero; braces holding plain text are text.
  BOOST_TEST(expandScriptValue("{$[WORD] + 1}", fixed) == "1");
  BOOST_TEST(expandScriptValue("say={hello world}", fixed) == "say={hello world}");
  BOOST_TEST(expandScriptValue("a=$[APPLES],b=$[NOPE]", fixed) == "a=3,b=$[NOPE]");
}
