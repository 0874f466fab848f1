// pMarineViewer's page served by another viewer: its own title, its additions in the head
// and at the end of the body, the viewer's scripts still there.
#include <boost/test/unit_test.hpp>

#include "ViewerPage.h"

BOOST_AUTO_TEST_CASE(the_page_gets_its_title_and_additions) {
  const std::string html = viewerPage("alogview", "<style>#x{}</style>", "<script>y()</script>");
  BOOST_TEST(html.find("<title>alogview</title>") != std::string::npos);
  BOOST_TEST(html.find("pMarineViewer</title>") == std::string::npos);
  BOOST_TEST(html.find("<style>#x{}</style></head>") != std::string::npos);
  BOOST_TEST(html.find("<script>y()</script></body>") != std::string::npos);
  BOOST_TEST(html.find("viewer.js") != std::string::npos);
}
