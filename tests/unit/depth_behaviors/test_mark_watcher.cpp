#include <boost/test/unit_test.hpp>

#include "MarkWatcher.h"

BOOST_AUTO_TEST_CASE(string_marks_change_on_a_new_value_only) {
  InfoBuffer buffer;
  MarkWatcher mark("GPS_UPDATE_RECEIVED");
  BOOST_CHECK(!mark.changed(buffer));  // nothing posted yet
  buffer.setValue("GPS_UPDATE_RECEIVED", "RCVD_1");
  BOOST_CHECK(mark.changed(buffer));  // the first value counts
  BOOST_CHECK(!mark.changed(buffer));
  buffer.setValue("GPS_UPDATE_RECEIVED", "RCVD_1");  // posted again, same value
  BOOST_CHECK(!mark.changed(buffer));
  buffer.setValue("GPS_UPDATE_RECEIVED", "RCVD_2");
  BOOST_CHECK(mark.changed(buffer));
}

BOOST_AUTO_TEST_CASE(numeric_marks_and_unset_names) {
  InfoBuffer buffer;
  MarkWatcher mark("FIX_TIME");
  buffer.setValue("FIX_TIME", 1000.25);
  BOOST_CHECK(mark.changed(buffer));
  buffer.setValue("FIX_TIME", 1000.2500001);  // a timestamp a fraction later
  BOOST_CHECK(mark.changed(buffer));
  BOOST_CHECK(!mark.changed(buffer));
  buffer.setValue("FIX_TIME", "1000.2500001");  // same text, now a string: not a new fix
  BOOST_CHECK(!mark.changed(buffer));
  MarkWatcher none;
  BOOST_CHECK(!none.changed(buffer));
}
