// uTermCommand's command table and prompt, with the guide's Listing 62.11 block: the start-up
// table, narrowing by cue, TAB completion, the selected cue, ENTER, the history, value types.
#include <boost/test/unit_test.hpp>

#include "TermCommands.h"
#include "TextContains.h"

using moos::test::contains;

namespace {

TermCommands alpha() {
  TermCommands t;
  std::string why;
  for (const char* spec : {"override_true    --> MOOS_MANUAL_OVERRIDE --> true",
                           "override_false   --> MOOS_MANUAL_OVERRIDE --> false",
                           "deploy_true --> DEPLOY --> true", "deploy_false --> DEPLOY --> false",
                           "return_true --> RETURN --> true", "return_false --> RETURN --> false"})
    BOOST_REQUIRE_MESSAGE(t.add(spec, why), why);
  return t;
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_start_up_table_lists_every_cue_with_quoted_strings) {
  TermCommands t = alpha();
  BOOST_TEST(t.commands().size() == 6u);
  const std::string s = t.screen();
  BOOST_TEST(contains(s, "  Cue             VarName               VarValue\n"), s);
  BOOST_TEST(contains(s, "  override_true   MOOS_MANUAL_OVERRIDE  \"true\"\n"), s);
  BOOST_TEST(contains(s, "  return_false    RETURN                \"false\"\n"), s);
  BOOST_TEST(s.ends_with("\n> "), s);
}

BOOST_AUTO_TEST_CASE(typing_narrows_tab_completes_and_a_full_cue_is_selected) {
  TermCommands t = alpha();
  t.type("o");
  BOOST_TEST(t.matches().size() == 2u);
  BOOST_TEST(!contains(t.screen(), "deploy_true"));
  BOOST_TEST(t.screen().ends_with("> o"));
  t.type("\t");
  BOOST_TEST(t.input() == "override_");
  t.type("f\t");
  BOOST_TEST(t.input() == "override_false");
  BOOST_REQUIRE(t.selected());
  const std::string s = t.screen();
  BOOST_TEST(contains(s, "override_false  MOOS_MANUAL_OVERRIDE  \"false\" <-- SELECT"), s);
  BOOST_TEST(!contains(s, "override_true"), s);
  // A cue no command starts with: an empty table, ENTER posts nothing.
  TermCommands u = alpha();
  u.type("xyz");
  BOOST_TEST(u.matches().empty());
  BOOST_TEST(u.type("\r").empty());
  BOOST_TEST(u.input().empty());
  // Backspace.
  u.type("dex\x7f");
  BOOST_TEST(u.input() == "de");
}

BOOST_AUTO_TEST_CASE(enter_posts_the_selected_command_and_the_arrows_walk_the_history) {
  TermCommands t = alpha();
  auto posts = t.type("deploy_true\r");
  BOOST_REQUIRE(posts.size() == 1u);
  BOOST_TEST(posts[0].var == "DEPLOY");
  BOOST_TEST(posts[0].poke.valueAt(0).sval == "true");
  BOOST_TEST(!posts[0].poke.valueAt(0).is_double);
  BOOST_TEST(t.input().empty());  // back to the whole list
  BOOST_TEST(t.matches().size() == 6u);
  t.type("override_false\n");
  BOOST_TEST(t.history() == std::vector<std::string>({"deploy_true", "override_false"}));
  t.type("\033[A");
  BOOST_TEST(t.input() == "override_false");
  t.type("\033");  // an arrow split across reads
  t.type("[A");
  BOOST_TEST(t.input() == "deploy_true");
  t.type("\033[B");
  BOOST_TEST(t.input() == "override_false");
  posts = t.type("\033[A\r");  // re-execute from the history
  BOOST_REQUIRE(posts.size() == 1u);
  BOOST_TEST(posts[0].cue == "deploy_true");
}

BOOST_AUTO_TEST_CASE(values_are_typed_as_the_poke_tools_type_them) {
  TermCommands t;
  std::string why;
  BOOST_REQUIRE(t.add("spd --> DESIRED_SPEED --> 1.5", why));
  BOOST_REQUIRE(t.add("label --> NOTE --> \"42\"", why));
  BOOST_REQUIRE(t.add("pts --> WPT_UPDATE --> points=1,2:3,4 # repeat --> x", why));
  const auto& c = t.commands();
  BOOST_TEST(c[0].poke.valueAt(0).is_double);
  BOOST_TEST(c[0].poke.valueAt(0).dval == 1.5);
  BOOST_TEST(!c[1].poke.valueAt(0).is_double);
  BOOST_TEST(c[1].poke.valueAt(0).sval == "42");
  BOOST_TEST(c[2].value == "points=1,2:3,4 # repeat --> x");
  BOOST_TEST(contains(t.screen(), "  spd    DESIRED_SPEED  1.5\n"), t.screen());
  BOOST_TEST(contains(t.screen(), "\"42\""));
  BOOST_TEST(!t.add("no arrows here", why));
  BOOST_TEST(!t.add("cue --> two words --> x", why));
  BOOST_REQUIRE(t.add("spd --> DESIRED_SPEED --> 2", why));  // the later mapping wins
  BOOST_TEST(t.commands().size() == 3u);
  BOOST_TEST(t.commands()[0].value == "2");
}
