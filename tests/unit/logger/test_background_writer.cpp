#include <boost/test/unit_test.hpp>

#include "BackgroundWriter.h"
#include "LoggerTestDir.h"

BOOST_AUTO_TEST_CASE(writes_chunks_in_order_to_each_file) {
  LoggerTestDir dir;
  BackgroundWriter w;
  std::string error;
  auto a = w.open(dir.str() + "/a", error);
  auto b = w.open(dir.str() + "/b", error);
  BOOST_REQUIRE(a && b);
  std::string expected;
  for (int i = 0; i < 1000; ++i) {
    std::string line = "line " + std::to_string(i) + "\n";
    expected += line;
    w.write(*a, line);
    BOOST_TEST(line.empty());
  }
  std::string other = "other\n";
  w.write(*b, other);
  BOOST_TEST(w.waitWritten(5));
  BOOST_TEST(readFile(dir.str() + "/a") == expected);  // readable before close
  w.close();
  BOOST_TEST(readFile(dir.str() + "/b") == "other\n");
  BOOST_TEST(w.bytesWritten() == expected.size() + 6);
  BOOST_TEST(w.problem().empty());
  BOOST_TEST(w.bytesDropped() == 0u);
}

BOOST_AUTO_TEST_CASE(open_failure_is_an_error_not_an_exception) {
  BackgroundWriter w;
  std::string error;
  BOOST_TEST(!w.open("/nonexistent_folder_xyz/file.alog", error));
  BOOST_TEST(error.find("/nonexistent_folder_xyz/file.alog") != std::string::npos);
}

// /dev/full fails every write with ENOSPC, like a full disk.
BOOST_AUTO_TEST_CASE(full_disk_is_reported_retried_and_bounded) {
  BackgroundWriter::Options options;
  options.max_pending_bytes = 64;
  options.retry_interval_s = 0.05;
  BackgroundWriter w(options);
  std::string error;
  auto f = w.open("/dev/full", error);
  BOOST_REQUIRE(f);
  std::string chunk(40, 'x');
  w.write(*f, chunk);
  for (int i = 0; i < 100 && w.problem().empty(); ++i) w.waitWritten(0.02);
  BOOST_TEST(w.problem().find("/dev/full") != std::string::npos);
  BOOST_TEST(w.bytesPending() == 40u);  // kept for the retry
  std::string more(40, 'y');
  w.write(*f, more);  // over the bound: dropped whole
  BOOST_TEST(w.bytesDropped() == 40u);
  w.close();  // the last attempt fails too: counted as lost
  BOOST_TEST(w.bytesDropped() == 80u);
  BOOST_TEST(w.bytesPending() == 0u);
}

BOOST_AUTO_TEST_CASE(writes_after_close_are_dropped) {
  LoggerTestDir dir;
  BackgroundWriter w;
  std::string error;
  auto f = w.open(dir.str() + "/a", error);
  BOOST_REQUIRE(f);
  w.close();
  std::string late = "late\n";
  w.write(*f, late);
  BOOST_TEST(w.bytesDropped() == 5u);
}

BOOST_AUTO_TEST_CASE(one_failing_file_does_not_hold_up_the_others) {
  LoggerTestDir dir;
  BackgroundWriter::Options options;
  options.max_pending_bytes = 64;
  options.retry_interval_s = 0.05;
  BackgroundWriter w(options);
  std::string error;
  auto full = w.open("/dev/full", error);
  auto good = w.open(dir.str() + "/good", error);
  BOOST_REQUIRE(full && good);
  std::string bad(60, 'x'), line = "kept\n";
  w.write(*full, bad);
  w.write(*good, line);
  for (int i = 0; i < 100 && readFile(dir.str() + "/good").empty(); ++i) w.waitWritten(0.02);
  BOOST_TEST(readFile(dir.str() + "/good") == "kept\n");
  std::string more(100, 'z');  // over the bound, but for a healthy file
  w.write(*good, more);
  w.close();
  BOOST_TEST(readFile(dir.str() + "/good") == "kept\n" + std::string(100, 'z'));
  BOOST_TEST(w.bytesDropped() == 60u);
}
