// uMACView's model: appcasts filed by node and app in the order heard, the counts of the
// panes (AC, CW, RW), the first node picked until the user picks, the picked app's report.
#include <boost/test/unit_test.hpp>

#include "MacViewPanes.h"
#include "TextContains.h"

using moos::test::contains;

namespace {

AppCast cast(const std::string& node, const std::string& app, unsigned iter, bool run_warning) {
  AppCast c;
  c.setNodeName(node);
  c.setProcName(app);
  c.setIteration(iter);
  c.setMessages("Report of " + app + " on " + node + "\n");
  if (run_warning) c.addRunWarning("something is late");
  return c;
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_panes_count_and_show_what_was_picked) {
  MacViewPanes p;
  BOOST_TEST(p.add(cast("alpha", "pHelmIvP", 1, false)));
  BOOST_TEST(p.node() == "alpha");  // the first node heard
  BOOST_TEST(p.add(cast("alpha", "uSimMarine", 1, true)));
  BOOST_TEST(p.add(cast("bravo", "pHelmIvP", 1, false)));  // a new node changes the panes
  p.add(cast("alpha", "pHelmIvP", 2, false));
  std::string j = p.json();
  BOOST_TEST(contains(j,
                      "\"nodes\":[{\"name\":\"alpha\",\"ac\":3,\"cw\":0,\"rw\":1},"
                      "{\"name\":\"bravo\",\"ac\":1,\"cw\":0,\"rw\":0}]"),
             j);
  BOOST_TEST(contains(j,
                      "\"apps\":[{\"name\":\"pHelmIvP\",\"ac\":2,\"cw\":0,\"rw\":0},"
                      "{\"name\":\"uSimMarine\",\"ac\":1,\"cw\":0,\"rw\":1}]"),
             j);
  BOOST_TEST(contains(j, "\"report\":\"\""), j);  // no app picked yet
  p.select("alpha", "uSimMarine");
  j = p.json();
  BOOST_TEST(contains(j, "Report of uSimMarine on alpha"), j);
  BOOST_TEST(contains(j, "something is late"), j);
  // Another node's update does not change what is shown; the shown node's does.
  BOOST_TEST(!p.add(cast("bravo", "pHelmIvP", 2, false)));
  BOOST_TEST(p.add(cast("alpha", "uSimMarine", 2, false)));
  p.select("bravo", "");
  BOOST_TEST(contains(p.json(), "\"apps\":[{\"name\":\"pHelmIvP\",\"ac\":2"));
}
