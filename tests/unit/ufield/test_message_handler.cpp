// uFldMessageHandler's unpacking of node messages (users guide ch. 96).
#include <boost/test/unit_test.hpp>

#include "MessageHandler.h"

namespace {
MessageHandlerConfig config(bool strict = false) {
  MessageHandlerConfig c;
  c.community = "bravo";
  c.strict_addressing = strict;
  return c;
}
}  // namespace

// 96.3: SPEED=2.5 posted as a double, with alpha as the auxiliary source.
BOOST_AUTO_TEST_CASE(a_message_for_this_node_becomes_a_post) {
  MessageHandler h(config());
  Postings posts = h.handle("src_node=alpha,dest_node=bravo,var_name=SPEED,double_val=2.5", 10);
  BOOST_REQUIRE_EQUAL(posts.size(), 1u);
  BOOST_TEST(posts[0].var == "SPEED");
  BOOST_TEST(posts[0].is_double);
  BOOST_TEST(posts[0].dval == 2.5);
  BOOST_TEST(posts[0].aux == "alpha");
  posts = h.handle("src_node=alpha,dest_node=BRAVO,var_name=INFO,string_val=\"good,bad\"", 11);
  BOOST_REQUIRE_EQUAL(posts.size(), 1u);
  BOOST_TEST(posts[0].sval == "good,bad");
  BOOST_TEST(h.valid() == 2u);
  BOOST_TEST(h.sources().at("alpha").total == 2u);
  BOOST_TEST(h.sources().at("alpha").last_var == "INFO");
}

BOOST_AUTO_TEST_CASE(node_and_app_as_auxiliary_source) {
  MessageHandlerConfig c = config();
  c.aux_node_and_app = true;
  MessageHandler h(c);
  Postings posts =
      h.handle("src_node=alpha,dest_node=bravo,var_name=X,string_val=1,src_app=pHelmIvP", 1);
  BOOST_REQUIRE_EQUAL(posts.size(), 1u);
  BOOST_TEST(posts[0].aux == "alpha:pHelmIvP");
}

BOOST_AUTO_TEST_CASE(strict_addressing_refuses_group_messages) {
  const std::string group_msg = "src_node=alpha,dest_group=red,var_name=X,string_val=1";
  MessageHandler loose(config(false));
  BOOST_TEST(loose.handle(group_msg, 1).size() == 1u);
  MessageHandler strict(config(true));
  BOOST_TEST(strict.handle(group_msg, 1).empty());
  BOOST_TEST(strict.rejected() == 1u);
  BOOST_TEST(strict.handle("src_node=alpha,dest_node=all,var_name=X,string_val=1", 1).empty());
  BOOST_TEST(strict.handle("src_node=alpha,dest_node=bravo,var_name=X,string_val=1", 1).size() ==
             1u);
}

BOOST_AUTO_TEST_CASE(messages_for_others_are_rejected_and_broken_ones_invalid) {
  MessageHandler h(config());
  BOOST_TEST(h.handle("src_node=alpha,dest_node=charlie,var_name=X,string_val=1", 1).empty());
  BOOST_TEST(h.handle("src_node=alpha,dest_node=bravo,string_val=1", 2).empty());
  BOOST_TEST(h.handle("nonsense", 3).empty());
  BOOST_TEST(h.rejected() == 1u);
  BOOST_TEST(h.invalid() == 2u);
  BOOST_TEST(h.recentInvalid().back() == "nonsense");
  BOOST_TEST(h.lastMessageTime() == 3.0);
}

BOOST_AUTO_TEST_CASE(flags_expand_the_counters) {
  MessageHandlerConfig c = config();
  c.msg_flags = {*MissionFlag::parse("GOOD_POSTING=true"),
                 *MissionFlag::parse("POSTING_COUNT=$[CTR]")};
  c.bad_msg_flags = {*MissionFlag::parse("TOTAL_BAD=$[BAD_CTR]")};
  MessageHandler h(c);
  h.handle("garbage", 1);  // invalid: no flag at all
  Postings good = h.handle("src_node=alpha,dest_node=bravo,var_name=RETURN,string_val=true", 2);
  BOOST_REQUIRE_EQUAL(good.size(), 3u);
  BOOST_TEST(good[1].var == "GOOD_POSTING");
  BOOST_TEST(good[1].sval == "true");
  BOOST_TEST(good[2].var == "POSTING_COUNT");
  BOOST_TEST(good[2].is_double);
  BOOST_TEST(good[2].dval == 2.0);
  Postings bad = h.handle("src_node=alpha,dest_node=zed,var_name=RETURN,string_val=true", 3);
  BOOST_REQUIRE_EQUAL(bad.size(), 1u);
  BOOST_TEST(bad[0].var == "TOTAL_BAD");
  BOOST_TEST(bad[0].dval == 2.0);
}

BOOST_AUTO_TEST_CASE(summary_is_posted_when_the_totals_change) {
  MessageHandler h(config());
  Postings first = h.summary();
  BOOST_REQUIRE_EQUAL(first.size(), 1u);
  BOOST_TEST(first[0].var == "UMH_SUMMARY_MSGS");
  BOOST_TEST(first[0].sval == "total=0,valid=0,rejected=0");
  BOOST_TEST(h.summary().empty());
  h.handle("src_node=alpha,dest_node=bravo,var_name=X,string_val=1", 1);
  h.handle("src_node=alpha,dest_node=bravo,var_name=X,string_val=2", 1);
  h.handle("src_node=alpha,dest_node=bravo,var_name=X,string_val=3", 1);
  BOOST_TEST(h.summary()[0].sval == "total=3,valid=3,rejected=0");
}
