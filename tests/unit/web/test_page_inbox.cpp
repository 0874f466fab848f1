// The page messages queued for the app thread: taken oldest first, and a flooding page's
// messages dropped beyond the cap.
#include <boost/test/unit_test.hpp>

#include "PageInbox.h"

BOOST_AUTO_TEST_CASE(messages_are_taken_oldest_first_and_once) {
  PageInbox inbox;
  inbox.push(1, {{"t", "hello"}});
  inbox.push(2, {{"t", "click"}, {"x", "3"}});
  PageInbox::Queue q = inbox.take();
  BOOST_REQUIRE(q.size() == 2u);
  BOOST_TEST(q[0].first == 1u);
  BOOST_TEST(pageText(q[0].second, "t") == "hello");
  BOOST_TEST(pageText(q[1].second, "x") == "3");
  BOOST_TEST(inbox.take().empty());
}

BOOST_AUTO_TEST_CASE(a_flooding_page_loses_what_is_beyond_the_cap) {
  PageInbox inbox;
  for (size_t i = 0; i < PageInbox::kMaxQueued + 50; ++i)
    inbox.push(7, {{"t", "view"}, {"i", std::to_string(i)}});
  PageInbox::Queue q = inbox.take();
  BOOST_TEST(q.size() == PageInbox::kMaxQueued);
  BOOST_TEST(pageText(q.back().second, "i") == std::to_string(PageInbox::kMaxQueued - 1));
  inbox.push(7, {{"t", "hello"}});
  BOOST_TEST(inbox.take().size() == 1u);  // room again once taken
}
