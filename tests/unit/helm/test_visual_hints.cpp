#include <boost/test/unit_test.hpp>

#include "VisualHints.h"
#include "XYPoint.h"
#include "XYSegList.h"

// Alpha's waypoint hints: the unprefixed ones style the seglist, nextpt_* the next point.
BOOST_AUTO_TEST_CASE(prefixed_and_plain_hints) {
  VisualHints h;
  BOOST_CHECK(h.set("nextpt_color=yellow"));
  BOOST_CHECK(h.set("nextpt_vertex_size=8, nextpt_lcolor=gray70"));
  BOOST_CHECK(h.set("vertex_color=dodger_blue, edge_color=white"));
  BOOST_CHECK(h.set("vertex_size=5, edge_size=1"));
  BOOST_CHECK(!h.set("vertex_size"));
  BOOST_CHECK(!h.set("a=1, broken"));
  BOOST_CHECK_EQUAL(h.get("a"), "");  // a refused spec adds nothing
  BOOST_CHECK_EQUAL(h.get("NEXTPT_COLOR"), "yellow");

  XYPoint pt(1, 2);
  h.apply(pt, "nextpt_");
  BOOST_CHECK_EQUAL(pt.get_vertex_color(), "yellow");
  BOOST_CHECK_EQUAL(pt.get_label_color(), "gray70");
  BOOST_CHECK_EQUAL(pt.get_vertex_size(), 8);

  XYSegList seg;
  seg.add_vertex(0, 0);
  h.apply(seg);
  BOOST_CHECK_EQUAL(seg.get_vertex_color(), "dodger_blue");
  BOOST_CHECK_EQUAL(seg.get_edge_color(), "white");
  BOOST_CHECK_EQUAL(seg.get_vertex_size(), 5);
  BOOST_CHECK_EQUAL(seg.get_label_color(), "");  // nextpt_lcolor is not for the seglist
}
