#include <boost/test/unit_test.hpp>

#include "HistoryLog.h"
#include "scope_test_mail.h"

BOOST_AUTO_TEST_CASE(identical_source_and_value_fold_into_one_entry) {
  HistoryLog h;
  h.add(mailDouble("H", 113, "pHelmIvP", 21.67));
  for (int i = 0; i < 13; ++i) h.add(mailDouble("H", 114, "pHelmIvP", 22 + i));
  h.add(mailDouble("H", 114, "other", 40));  // another source starts a new entry
  h.add(mailDouble("H", 113, "other", 41));
  BOOST_REQUIRE_EQUAL(h.entries().size(), 4u);
  BOOST_CHECK_EQUAL(h.entries()[0].count, 1u);
  BOOST_CHECK_EQUAL(h.entries()[1].count, 13u);
  BOOST_CHECK_EQUAL(h.entries()[1].msg.GetTime(), 34);  // the latest of the run
  BOOST_CHECK_EQUAL(h.entries()[2].msg.GetSource(), "other");
}

BOOST_AUTO_TEST_CASE(string_and_double_of_same_text_differ_and_capacity_holds) {
  HistoryLog h(3);
  h.add(mailString("H", "1"));
  h.add(mailDouble("H", 1));
  BOOST_CHECK_EQUAL(h.entries().size(), 2u);
  for (int i = 0; i < 10; ++i) h.add(mailDouble("H", i));
  BOOST_CHECK_EQUAL(h.entries().size(), 3u);
  BOOST_CHECK_EQUAL(h.entries().back().msg.GetDouble(), 9);
}
