// NodeMessage, with the guide's examples (users guide 95.4, 96.3-96.5).
#include <boost/test/unit_test.hpp>

#include "NodeMessage.h"

BOOST_AUTO_TEST_CASE(the_guides_builder_example_serializes_as_documented) {
  NodeMessage m;
  m.setSourceNode("alpha");
  m.setDestNode("bravo");
  m.setVarName("FOOBAR");
  m.setStringVal("hello");
  BOOST_TEST(m.getSpec() == "src_node=alpha,dest_node=bravo,var_name=FOOBAR,string_val=hello");
  BOOST_TEST(m.valid());
  BOOST_TEST(m.length() == 5u);  // 95.4.3: the string_val's characters
}

BOOST_AUTO_TEST_CASE(a_string_value_with_commas_is_quoted_once) {
  NodeMessage m;
  m.setSourceNode("alpha");
  m.setDestNode("bravo");
  m.setVarName("INFO");
  m.setStringVal("good,bad,ugly");
  BOOST_TEST(m.getSpec() ==
             "src_node=alpha,dest_node=bravo,var_name=INFO,string_val=\"good,bad,ugly\"");
  m.setStringVal("\"a,b\"");
  BOOST_TEST(m.getSpec().find("string_val=\"a,b\"") != std::string::npos);
  const NodeMessage back = string2NodeMessage(
      "src_node=alpha,dest_node=bravo,var_name=INFO,string_val=\"good,bad,ugly\"");
  BOOST_TEST(back.getStringVal() == "good,bad,ugly");
  BOOST_TEST(back.length() == 13u);
}

BOOST_AUTO_TEST_CASE(double_values_parse_as_numbers) {
  auto m = parseNodeMessage("src_node=alpha,dest_node=bravo,var_name=SPEED,double_val=2.5");
  BOOST_REQUIRE(m);
  BOOST_TEST(m->isDouble());
  BOOST_TEST(m->getDoubleVal() == 2.5);
  BOOST_TEST(m->getSpec() == "src_node=alpha,dest_node=bravo,var_name=SPEED,double_val=2.5");
  BOOST_TEST(!parseNodeMessage("src_node=a,dest_node=b,var_name=S,double_val=fast"));
  BOOST_TEST(!parseNodeMessage("src_node=a,dest_node=b,var_name=S,double_val=1,string_val=x"));
}

BOOST_AUTO_TEST_CASE(several_destinations_and_a_group) {
  auto m = parseNodeMessage(
      "src_node=alpha,dest_node=bravo:charlie:gilda,dest_group=red_team,var_name=FOOBAR,"
      "string_val=hello");
  BOOST_REQUIRE(m);
  BOOST_TEST(m->destNodes() == (std::vector<std::string>{"bravo", "charlie", "gilda"}));
  BOOST_TEST(m->getDestGroup() == "red_team");
  BOOST_TEST(m->valid());
}

BOOST_AUTO_TEST_CASE(a_value_holding_equals_signs_is_kept_whole) {
  auto m =
      parseNodeMessage("src_node=abe,dest_node=ben,var_name=UPDATE_LOITER,string_val=speed=2.4");
  BOOST_REQUIRE(m);
  BOOST_TEST(m->getStringVal() == "speed=2.4");
}

BOOST_AUTO_TEST_CASE(messages_missing_parts_are_invalid) {
  BOOST_TEST(!string2NodeMessage("dest_node=b,var_name=X,string_val=1").valid());
  BOOST_TEST(!string2NodeMessage("src_node=a,var_name=X,string_val=1").valid());
  BOOST_TEST(!string2NodeMessage("src_node=a,dest_node=b,string_val=1").valid());
  BOOST_TEST(!string2NodeMessage("src_node=a,dest_node=b,var_name=X").valid());
  BOOST_TEST(!parseNodeMessage("garbage"));
  BOOST_TEST(!string2NodeMessage("garbage").valid());
}
