#include <boost/test/unit_test.hpp>
#include <sstream>

#include "AlogEntryLines.h"
#include "CollisionTally.h"

BOOST_AUTO_TEST_CASE(counts_averages_and_exit_codes) {
  EntryMaker make;
  CollisionTally t;
  std::string event;
  BOOST_TEST(t.exitCode() == 3);
  t.add(make("10.0 ENCOUNTER uFldCollisionDetect 16.0 "), event);
  BOOST_TEST(event.empty());
  BOOST_TEST(t.exitCode() == 0);
  t.add(make("69.1491 COLLISION uFldCollisionDetect 5.17 "), event);
  BOOST_TEST(event == "69.149,COLLISION,5.17");
  t.add(make("80.0 NEAR_MISS uFldCollisionDetect 9.41 "), event);
  BOOST_TEST(event == "80.000,NEAR_MISS,9.41");
  BOOST_TEST(t.exitCode() == 2);
  std::ostringstream os;
  t.printTerse(os);
  BOOST_TEST(os.str() == "1/1/1\n");
  std::ostringstream full;
  t.printReport(full, 7686);
  BOOST_TEST(full.str().find("7,686 total alog file lines.\n\n=====") == 0u);
  BOOST_TEST(full.str().find("Encounters:  1  (avg 16.00 m)\nNear Misses: 1  (avg 9.41 m)\n"
                             "Collisions:  1  (avg 5.17 m)\n") != std::string::npos);
  BOOST_TEST(full.str().find("Collision Worst: 5.17") != std::string::npos);
}
