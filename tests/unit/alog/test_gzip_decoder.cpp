// GzipDecoder and AlogReader on compressed logs: members one after another (pLogger writes
// one per chunk), bytes handed out in whatever sizes the caller asks, and data cut short
// or damaged read up to the damage with an error that says where.
#include <fcntl.h>
#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <string>

#include "AlogReader.h"
#include "AlogTestFiles.h"
#include "GzipDecoder.h"
#include "GzipMember.h"

namespace {

// Everything `decoder` gives, read `step` bytes at a time; `error` gets its error, if any.
std::string drain(GzipDecoder& decoder, size_t step, std::string& error) {
  std::string out;
  std::string buf(step, '\0');
  for (;;) {
    const ssize_t n = decoder.read(buf.data(), buf.size());
    if (n > 0) {
      out.append(buf.data(), static_cast<size_t>(n));
      continue;
    }
    if (n < 0) error = decoder.error();
    return out;
  }
}

std::string gunzipFile(const TempFile& f, size_t step, std::string& error) {
  const int fd = ::open(f.str().c_str(), O_RDONLY);
  BOOST_REQUIRE(fd >= 0);
  BOOST_REQUIRE(isGzipFile(fd));
  GzipDecoder decoder(fd);
  const std::string out = drain(decoder, step, error);
  ::close(fd);
  return out;
}

std::string lines(int n) {
  std::string out;
  for (int i = 0; i < n; ++i)
    out += std::to_string(i) + ".00000 NAV_X src " + std::to_string(i) + "\n";
  return out;
}

}  // namespace

BOOST_AUTO_TEST_CASE(members_follow_one_another_in_any_read_size) {
  const std::string a = lines(1000), b = lines(10), c = lines(5000);
  TempFile f(gzipMember(a) + gzipMember("") + gzipMember(b) + gzipMember(c));
  for (size_t step : {size_t{1}, size_t{7}, size_t{4096}, size_t{1} << 20}) {
    std::string error;
    BOOST_TEST(gunzipFile(f, step, error) == a + b + c);
    BOOST_TEST(error == "");
  }
}

BOOST_AUTO_TEST_CASE(plain_files_are_no_gzip) {
  TempFile f(lines(3));
  const int fd = ::open(f.str().c_str(), O_RDONLY);
  BOOST_TEST(!isGzipFile(fd));
  ::close(fd);
}

BOOST_AUTO_TEST_CASE(data_cut_short_gives_what_came_before_and_says_where) {
  const std::string first = lines(2000), second = lines(3000);
  const std::string gz1 = gzipMember(first), gz2 = gzipMember(second);
  const size_t cut = gz1.size() + gz2.size() / 2;
  TempFile f((gz1 + gz2).substr(0, cut));
  std::string error;
  const std::string out = gunzipFile(f, 4096, error);
  // The whole first member, then as much of the second as its data held.
  BOOST_TEST(out.size() >= first.size());
  BOOST_TEST((first + second).compare(0, out.size(), out) == 0);
  BOOST_TEST(error == "gzip data cut short: the member starting at compressed byte " +
                          std::to_string(gz1.size()) + " ends at byte " + std::to_string(cut) +
                          " without its trailer");
}

BOOST_AUTO_TEST_CASE(corrupt_data_is_an_error) {
  std::string gz = gzipMember(lines(3000));
  for (size_t i = 40; i < 80; ++i) gz[i] = static_cast<char>(gz[i] ^ 0x5a);
  TempFile f(gz);
  std::string error;
  gunzipFile(f, 4096, error);
  BOOST_TEST(error.find("corrupt gzip data in the member starting at compressed byte 0") == 0u,
             error);
}

BOOST_AUTO_TEST_CASE(the_reader_splits_compressed_logs_into_lines) {
  const std::string log = std::string(kSmallLog) + lines(20000);
  std::string gz;
  for (size_t at = 0; at < log.size(); at += 50000) gz += gzipMember(log.substr(at, 50000));
  TempFile f(gz);
  AlogReader reader;
  BOOST_REQUIRE(reader.open(f.str()));
  AlogEntry e;
  int entries = 0;
  while (reader.nextEntry(e)) ++entries;
  // Members cut lines in the middle: the reader joins them as it does across blocks.
  BOOST_TEST(entries == 7 + 20000);
  BOOST_TEST(reader.firstBadLine() == 0u);
  BOOST_TEST(!reader.readFailed());
  BOOST_REQUIRE(reader.logStart().has_value());
  BOOST_TEST(*reader.logStart() == 1000.5);
}

BOOST_AUTO_TEST_CASE(the_reader_reports_a_cut_compressed_log) {
  const std::string gz = gzipMember(std::string(kSmallLog) + lines(20000));
  TempFile f(gz.substr(0, gz.size() - 100));
  AlogReader reader;
  BOOST_REQUIRE(reader.open(f.str()));
  AlogEntry e;
  int entries = 0;
  while (reader.nextEntry(e)) ++entries;
  BOOST_TEST(entries > 15000);
  BOOST_TEST(reader.readFailed());
  BOOST_TEST(reader.error().find("gzip data cut short") != std::string::npos);
  BOOST_TEST(reader.firstBadLine() == reader.lineNumber());  // the last line, cut
}
