#include <boost/test/unit_test.hpp>

#include "AlogClipper.h"
#include "AlogReader.h"
#include "AlogTestFiles.h"
#include "OutputBuffer.h"

BOOST_AUTO_TEST_CASE(keeps_window_and_counts_the_rest) {
  TempFile in(kSmallLog), out;
  AlogReader reader;
  BOOST_REQUIRE(reader.open(in.str()));
  OutputBuffer buffer;
  BOOST_REQUIRE(buffer.openFile(out.str()));
  AlogClipper clipper(TimeWindow{1.5, 3.0});
  clipper.run(reader, buffer);
  buffer.close();
  const ClipTally& t = clipper.tally();
  BOOST_TEST(t.lines == 7u);
  BOOST_TEST(t.front_lines == 2u);
  BOOST_TEST(t.back_lines == 1u);
  const std::string text = out.read();
  BOOST_TEST(text.find("%% LOGSTART") != std::string::npos);
  BOOST_TEST(text.find("NAV_Y") == std::string::npos);
  BOOST_TEST(text.find("DEPLOY") != std::string::npos);
}
