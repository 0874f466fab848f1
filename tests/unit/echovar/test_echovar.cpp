// The pEchoVar engine on the guide's examples (ch. 57): echoes, flips, the cycle check,
// conditions with and without held mail, and echo_latest_only.
#include <boost/test/unit_test.hpp>

#include "EchoCycle.h"
#include "EchoVar.h"

namespace {

EchoVar configured(const std::vector<std::string>& echoes,
                   const std::vector<std::string>& conditions = {}) {
  EchoVar e;
  std::string why;
  for (const std::string& line : echoes) BOOST_REQUIRE_MESSAGE(e.addEcho(line, why), why);
  for (const std::string& c : conditions) BOOST_REQUIRE_MESSAGE(e.addCondition(c, why), why);
  BOOST_REQUIRE(e.finishConfig().empty());
  return e;
}

std::vector<std::string> texts(const std::vector<EchoMail>& posts) {
  std::vector<std::string> out;
  for (const EchoMail& p : posts)
    out.push_back(p.var + "=" +
                  (p.value.isNumber() ? std::to_string(int(p.value.number())) : p.value.string()));
  return out;
}

using Strings = std::vector<std::string>;

}  // namespace

// Listing 57.1/57.6: one source to several targets, each value posted with its type.
BOOST_AUTO_TEST_CASE(echoes_post_every_value_on_each_target_keeping_its_type) {
  EchoVar e = configured({"NAV_X -> NAV_XX", "NAV_X -> NAV_XPOS", "GPS_SPEED->NAV_SPEED"});
  e.onMail({"NAV_X", 12.0});
  e.onMail({"NAV_X", 13.0});
  e.onMail({"GPS_SPEED", "fast"});
  e.onMail({"OTHER", 1.0});
  const auto posts = e.iterate();
  BOOST_TEST(texts(posts) == (Strings{"NAV_XX=12", "NAV_XPOS=12", "NAV_XX=13", "NAV_XPOS=13",
                                      "NAV_SPEED=fast"}),
             boost::test_tools::per_element());
  BOOST_TEST(posts[0].value.isNumber());
  BOOST_TEST(posts[4].value.isString());
  BOOST_TEST(e.echoes()[0].hits == 2u);
  BOOST_TEST(e.echoes()[0].posts == 2u);
  BOOST_TEST(e.iterate().empty());  // nothing new
}

BOOST_AUTO_TEST_CASE(bad_echo_lines_are_refused) {
  EchoVar e;
  std::string why;
  BOOST_TEST(!e.addEcho("GPS_X NAV_X", why));
  BOOST_TEST(!e.addEcho("GPS_X -> ", why));
  BOOST_TEST(!e.addEcho("GPS X -> NAV_X", why));
  BOOST_TEST(why == "expected echo = SOURCE_VAR -> DEST_VAR");
}

// Listing 57.6 with lines 10-11 uncommented: NAV_Y -> NAV_YY -> FOOBAR -> NAV_Y.
BOOST_AUTO_TEST_CASE(an_echo_cycle_disables_everything) {
  EchoVar e;
  std::string why;
  for (const char* line : {"NAV_X -> NAV_XX", "NAV_Y -> NAV_YY", "NAV_YY -> FOOBAR",
                           "FOOBAR -> NAV_Y", "NAV_SPEED -> NAV_SPEED_ALT"})
    BOOST_REQUIRE(e.addEcho(line, why));
  const auto problems = e.finishConfig();
  BOOST_REQUIRE_EQUAL(problems.size(), 1u);
  BOOST_TEST(e.disabled());
  BOOST_TEST(e.cycleText() == "NAV_Y -> NAV_YY -> FOOBAR -> NAV_Y");
  BOOST_TEST(problems[0].find("NAV_Y -> NAV_YY -> FOOBAR -> NAV_Y") != std::string::npos);
  e.onMail({"NAV_X", 1.0});
  BOOST_TEST(e.iterate().empty());
}

BOOST_AUTO_TEST_CASE(cycle_search_finds_self_loops_and_ignores_diamonds) {
  using Edges = std::vector<std::pair<std::string, std::string>>;
  BOOST_TEST(!findEchoCycle(Edges{{"A", "B"}, {"A", "C"}, {"B", "D"}, {"C", "D"}}));
  auto self = findEchoCycle(Edges{{"A", "A"}});
  BOOST_REQUIRE(self);
  BOOST_TEST(*self == (Strings{"A", "A"}));
}

// Section 57.2.2 / Listing 57.2: ALPHA flipped to BRAVO, only fields mapped, only when
// certainty=1; the output keeps the source's field order.
BOOST_AUTO_TEST_CASE(flip_of_the_guide_maps_fields_under_its_filter) {
  EchoVar e;
  std::string why;
  for (const char* line :
       {"source_variable = ALPHA", "dest_variable  = BRAVO", "source_separator = ,",
        "dest_separator = ,", "filter        = certainty=1", "component     = ypos -> y",
        "component     = xpos -> x"})
    BOOST_REQUIRE_MESSAGE(e.addFlipLine("1", line, why), why);
  BOOST_REQUIRE(e.finishConfig().empty());
  BOOST_TEST(e.subscriptions() == Strings{"ALPHA"});
  e.onMail({"ALPHA", "xpos=23, ypos=-49, depth=20, age=19.3, certainty=1"});
  e.onMail({"ALPHA", "xpos=5, ypos=6, certainty=0"});
  BOOST_TEST(texts(e.iterate()) == Strings{"BRAVO=x=23,y=-49"});
  BOOST_TEST(e.flips()[0].hits == 2u);
  BOOST_TEST(e.flips()[0].posts == 1u);
}

// Listing 57.6's flip: NODE_REPORT_LOCAL's X and Y, '#'-separated, for kayaks only
// (`type == kayak` matches the report's TYPE=kayak).
BOOST_AUTO_TEST_CASE(flip_of_the_alpha_example_on_a_node_report) {
  FlipMapping f;
  std::string why;
  for (const char* line : {"source_variable  = NODE_REPORT_LOCAL", "dest_variable    = FOOBAR",
                           "source_separator = ,", "dest_separator   = #", "filter = type == kayak",
                           "component = X -> xpos", "component = Y -> ypos"})
    BOOST_REQUIRE_MESSAGE(f.configure(line, why), why);
  BOOST_TEST(f.problem().empty());
  BOOST_TEST(f.filterText() == "type:kayak");
  const std::string report = "NAME=alpha,X=12.5,Y=-40.1,SPD=2,HDG=180,TYPE=kayak,LENGTH=4";
  BOOST_TEST(*f.apply(report) == "xpos=12.5#ypos=-40.1");
  BOOST_TEST(!f.apply("NAME=b,X=1,Y=2,TYPE=uuv"));
  BOOST_TEST(!f.apply("NAME=b,TYPE=kayak"));  // no mapped field
}

BOOST_AUTO_TEST_CASE(incomplete_or_bad_flips_are_reported) {
  FlipMapping f;
  std::string why;
  BOOST_TEST(!f.configure("colour = red", why));
  BOOST_TEST(!f.configure("component = X", why));
  BOOST_TEST(!f.configure("filter = kayak", why));
  f.key = "2";
  BOOST_TEST(f.problem() == "flip:2 has no source_variable");
  BOOST_REQUIRE(f.configure("source_variable = A", why));
  BOOST_REQUIRE(f.configure("dest_variable = A", why));
  BOOST_TEST(f.problem() == "flip:2 has the same source and dest variable");

  EchoVar e;
  BOOST_REQUIRE(e.addFlipLine("3", "source_variable = A", why));
  const auto problems = e.finishConfig();
  BOOST_REQUIRE_EQUAL(problems.size(), 1u);
  BOOST_TEST(problems[0] == "flip:3 has no dest_variable: flip ignored");
  BOOST_TEST(e.flips().empty());
}

// Section 57.2.4: FOO apples, pears, grapes while DEGREES is unknown or warm; DEGREES=30
// then posts BAR="grapes" on that very iteration, and nothing else.
BOOST_AUTO_TEST_CASE(held_mail_keeps_only_the_latest_per_variable) {
  EchoVar e = configured({"FOO -> BAR", "ZIP -> ZAP"}, {"DEGREES <= 32"});
  e.onMail({"FOO", "apples"});
  BOOST_TEST(e.iterate().empty());
  e.onMail({"ZIP", 1.0});
  e.onMail({"FOO", "pears"});
  e.onMail({"DEGREES", 40.0});
  BOOST_TEST(e.iterate().empty());
  e.onMail({"FOO", "grapes"});
  BOOST_TEST(e.iterate().empty());
  BOOST_TEST(!e.conditionsMet());
  BOOST_TEST(e.heldCount() == 2u);
  e.onMail({"DEGREES", 30.0});
  BOOST_TEST(texts(e.iterate()) == (Strings{"ZAP=1", "BAR=grapes"}),
             boost::test_tools::per_element());
  BOOST_TEST(e.echoes()[0].hits == 3u);
  BOOST_TEST(e.echoes()[0].posts == 1u);
  e.onMail({"FOO", "kiwis"});
  BOOST_TEST(texts(e.iterate()) == Strings{"BAR=kiwis"});
}

// hold_messages = false: once DEGREES=30 arrives nothing is posted until FOO mail comes.
BOOST_AUTO_TEST_CASE(without_holding_mail_before_the_conditions_is_dropped) {
  EchoVar e = configured({"FOO -> BAR"}, {"DEGREES <= 32"});
  e.setHoldMessages(false);
  e.onMail({"FOO", "apples"});
  e.onMail({"FOO", "grapes"});
  BOOST_TEST(e.iterate().empty());
  e.onMail({"DEGREES", 30.0});
  BOOST_TEST(e.iterate().empty());
  e.onMail({"FOO", "plums"});
  BOOST_TEST(texts(e.iterate()) == Strings{"BAR=plums"});
  BOOST_TEST(e.subscriptions() == (Strings{"FOO", "DEGREES"}));
}

// Section 57.2.5: 40 mails in one iteration make one post with the latest value.
BOOST_AUTO_TEST_CASE(echo_latest_only_posts_once_per_iteration) {
  EchoVar e = configured({"FOO -> BAR"});
  e.setEchoLatestOnly(true);
  for (int i = 1; i <= 40; ++i) e.onMail({"FOO", double(i)});
  BOOST_TEST(texts(e.iterate()) == Strings{"BAR=40"});
  BOOST_TEST(e.echoes()[0].hits == 40u);
  BOOST_TEST(e.echoes()[0].posts == 1u);
}
