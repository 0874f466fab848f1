#include <boost/test/unit_test.hpp>

#include "ProcessTable.h"

BOOST_AUTO_TEST_CASE(ids_in_order_of_appearance_and_stable) {
  ProcessTable t;
  t.onClients("pHelmIvP,pNodeReporter,uXMS_1,", 10);
  t.onClients("pLogger,pHelmIvP,", 12);
  const auto& p = t.processes();
  BOOST_REQUIRE_EQUAL(p.size(), 4u);
  BOOST_CHECK_EQUAL(p[0].id, '1');
  BOOST_CHECK_EQUAL(p[1].id, 'a');
  BOOST_CHECK_EQUAL(p[3].name, "pLogger");
  BOOST_CHECK_EQUAL(p[3].id, 'c');
  BOOST_CHECK_EQUAL(p[0].listed_time, 12);
  BOOST_CHECK_EQUAL(p[1].listed_time, 10);
  BOOST_CHECK_EQUAL(t.byId('a')->name, "pNodeReporter");
  BOOST_CHECK(!t.byId('z'));
}

BOOST_AUTO_TEST_CASE(mail_times_and_marks) {
  ProcessTable t;
  t.onClients("A,B,", 1);
  t.onMail("A", 5);
  t.onMail("unknown", 5);
  BOOST_CHECK_EQUAL(t.processes()[0].mail_time, 5);
  BOOST_CHECK_EQUAL(t.processes()[1].mail_time, -1);
  t.setMark("A", ProcessTable::Mark::Included);
  t.setMark("B", ProcessTable::Mark::Excluded);
  BOOST_CHECK(t.isExcluded("B"));
  BOOST_CHECK(!t.isExcluded("A"));
  BOOST_CHECK(t.included() == std::vector<std::string>{"A"});
  t.clearMarks();
  BOOST_CHECK(t.included().empty());
}
