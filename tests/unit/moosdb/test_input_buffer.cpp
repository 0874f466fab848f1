// InputBuffer: units consumed from the head, room for a whole unit, no moves for a unit that
// fits, shrinking only when empty.
#include <boost/test/unit_test.hpp>
#include <cstring>

#include "InputBuffer.h"

using moos::db::InputBuffer;

namespace {
void put(InputBuffer& b, const std::string& s) {
  b.reserve(s.size(), 0);
  BOOST_REQUIRE(b.freeSpace() >= s.size());
  std::memcpy(b.tail(), s.data(), s.size());
  b.filled(s.size());
}
}  // namespace

BOOST_AUTO_TEST_CASE(fill_consume_and_grow_for_a_unit) {
  InputBuffer b;
  put(b, "hello world");
  BOOST_TEST(b.pending() == "hello world");
  b.consume(6);
  BOOST_TEST(b.pending() == "world");
  b.reserve(16, 1000);  // a 1000-byte unit starting at the head
  BOOST_TEST(b.capacity() >= 1000u);
  BOOST_TEST(b.pending() == "world");
  b.consume(5);
  BOOST_TEST(b.pending().empty());
}

BOOST_AUTO_TEST_CASE(unit_that_fits_is_not_moved) {
  InputBuffer b;
  b.reserve(4096, 0);
  put(b, std::string(100, 'a'));
  b.consume(50);
  const char* head = b.pending().data();
  b.reserve(4096, 200);  // fits from the head: stays where it is
  BOOST_TEST(b.pending().data() == head);
}

BOOST_AUTO_TEST_CASE(shrinks_only_when_empty) {
  InputBuffer b;
  b.reserve(1 << 20, 0);
  put(b, "x");
  b.shrinkIfIdle(1024);
  BOOST_TEST(b.capacity() >= (1u << 20));
  b.consume(1);
  b.shrinkIfIdle(1024);
  BOOST_TEST(b.capacity() == 1024u);
}
