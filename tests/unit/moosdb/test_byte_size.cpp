#include <boost/test/unit_test.hpp>

#include "ByteSize.h"

using moos::db::parseByteSize;

BOOST_AUTO_TEST_CASE(units) {
  BOOST_TEST(*parseByteSize("1048576") == 1048576u);
  BOOST_TEST(*parseByteSize("64K") == 65536u);
  BOOST_TEST(*parseByteSize("32M") == 32u << 20);
  BOOST_TEST(*parseByteSize("32MiB") == 32u << 20);
  BOOST_TEST(*parseByteSize("1g") == 1u << 30);
  BOOST_TEST(*parseByteSize("100B") == 100u);
  BOOST_TEST(!parseByteSize(""));
  BOOST_TEST(!parseByteSize("-1"));
  BOOST_TEST(!parseByteSize("12Q"));
  BOOST_TEST(!parseByteSize("M"));
}
