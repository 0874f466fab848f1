#include <boost/test/unit_test.hpp>

#include "AlogParer.h"
#include "AlogReader.h"
#include "AlogTestFiles.h"
#include "OutputBuffer.h"

BOOST_AUTO_TEST_CASE(pares_outside_windows_and_hits_everywhere) {
  TempFile in(
      "%% LOGSTART 1\n10.0 BIG s a\n49.0 BIG s b\n50.0 MARK s m\n52.0 BIG s c\n"
      "90.0 BIG s d\n91.0 APP_ITER_GAP s 1\n92.0 NAV_X s 1\n");
  PareOptions o;
  o.mark_vars.addList("MARK");
  o.pare_vars.addList("BIG");
  o.hit_vars.addList("*ITER_GAP");
  o.window = 10;
  AlogReader first, second;
  BOOST_REQUIRE(first.open(in.str()));
  BOOST_REQUIRE(second.open(in.str()));
  TempFile out;
  OutputBuffer buffer;
  BOOST_REQUIRE(buffer.openFile(out.str()));
  AlogParer parer(o);
  parer.findMarks(first);
  parer.pare(second, buffer);
  buffer.close();
  BOOST_TEST(out.read() ==
             "%% LOGSTART 1\n49.0 BIG s b\n50.0 MARK s m\n52.0 BIG s c\n92.0 NAV_X s 1\n");
  BOOST_TEST(parer.tally().pared == 2u);
  BOOST_TEST(parer.tally().hit == 1u);
}

BOOST_AUTO_TEST_CASE(wildcard_lists) {
  WildcardList l;
  l.addList("BHV_IPF, VIEW_*,*ITER_LEN");
  BOOST_TEST(l.matches("VIEW_POINT"));
  BOOST_TEST(l.matches("PHELMIVP_ITER_LEN"));
  BOOST_TEST(!l.matches("NAV_X"));
}
