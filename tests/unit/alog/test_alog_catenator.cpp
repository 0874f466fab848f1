#include <boost/test/unit_test.hpp>

#include "AlogCatenator.h"
#include "AlogTestFiles.h"
#include "OutputBuffer.h"

BOOST_AUTO_TEST_CASE(orders_by_logstart_and_shifts_times) {
  TempFile later(
      "%% LOGSTART 110\n-1.0 OLD s x\n1.00000         B                    s               2 \n");
  TempFile earlier("%% LOGSTART 100\n1.0 A s 1\n5.0 A s 3\n");
  AlogCatenator cat;
  std::string error;
  BOOST_REQUIRE(cat.precheck({later.str(), earlier.str()}, error));
  TempFile out;
  OutputBuffer buffer;
  BOOST_REQUIRE(buffer.openFile(out.str()));
  BOOST_REQUIRE(cat.write(buffer, nullptr, error));
  buffer.close();
  BOOST_TEST(out.read() ==
             "%% LOGSTART 100\n1.0 A s 1\n5.0 A s 3\n"
             "11.000         B                    s               2 \n");
}

BOOST_AUTO_TEST_CASE(logs_of_one_session_are_ordered_by_their_first_entry) {
  // Equal LOGSTART (two parts cut from one log): chronological by the entries' times.
  TempFile second("%% LOGSTART 100\n300.0 B s 2\n");
  TempFile first("%% LOGSTART 100\n100.0 A s 1\n");
  AlogCatenator cat;
  std::string error;
  BOOST_REQUIRE(cat.precheck({second.str(), first.str()}, error));
  BOOST_TEST(cat.spans().front().path == first.str());
}

BOOST_AUTO_TEST_CASE(refuses_overlapping_sessions) {
  TempFile a("%% LOGSTART 100\n1.0 A s 1\n50.0 A s 2\n");
  TempFile b("%% LOGSTART 120\n1.0 B s 1\n");
  AlogCatenator cat;
  std::string error;
  BOOST_TEST(!cat.precheck({a.str(), b.str()}, error));
  BOOST_TEST(error.find("overlap") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(refuses_damaged_or_headerless_files) {
  TempFile cut("%% LOGSTART 100\n1.0 A s 1\n2.0 A s");
  TempFile bare("1.0 A s 1\n");
  AlogCatenator cat;
  std::string error;
  BOOST_TEST(!cat.precheck({cut.str()}, error));
  BOOST_TEST(error.find("first bad line 3") != std::string::npos);
  BOOST_TEST(!cat.precheck({bare.str()}, error));
  BOOST_TEST(error.find("LOGSTART") != std::string::npos);
}
