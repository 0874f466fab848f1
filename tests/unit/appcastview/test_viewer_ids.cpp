#include <boost/test/unit_test.hpp>

#include "ViewerIds.h"

BOOST_AUTO_TEST_CASE(ids_skip_the_command_keys_and_map_back) {
  std::string ids;
  for (size_t i = 0; viewerId(i); ++i) ids += *viewerId(i);
  BOOST_TEST(ids.substr(0, 6) == "abcdfg");
  BOOST_TEST(ids.size() == 56u);
  for (char reserved : std::string("ehnpru "))
    BOOST_TEST(ids.find(reserved) == std::string::npos, "reserved key '" << reserved << "'");
  for (size_t i = 0; i < ids.size(); ++i) BOOST_TEST(*viewerIndex(ids[i]) == i);
  BOOST_TEST(!viewerIndex('e'));
  BOOST_TEST(!viewerId(56));
}
