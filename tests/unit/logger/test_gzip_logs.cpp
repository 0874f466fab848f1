// CompressAlogs (essentials.md §4.2/§4.4): the .alog/.xlog become ROOT.alog.gz/ROOT.xlog.gz
// holding exactly what the plain files would, as gzip that stays readable while pLogger
// runs; the .ylog/.blog stay plain.
#include <boost/test/unit_test.hpp>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "AlogFormat.h"
#include "GzipMember.h"
#include "LogSession.h"
#include "LoggerTestDir.h"

namespace fs = std::filesystem;

namespace {

constexpr std::time_t kWhen = 1785954175;  // 2026-08-05 18:22:55 UTC
constexpr double kStart = 1000.0;

LogSessionOptions options(const std::string& parent, bool compress) {
  LogSessionOptions o = sessionOptions("LOG_GZ", parent, kStart);
  o.exclusion_log = true;
  o.compress = compress;
  return o;
}

std::string header(const std::string& path) { return banner(path, kStart); }

// The same traffic for every session: strings, doubles, a binary payload, exclusions.
void logTraffic(LogSession& s, int n) {
  for (int i = 0; i < n; ++i) {
    CMOOSMsg d(MOOS_NOTIFY, "NAV_X", 0.5 * i, kStart + 0.01 * i);
    d.SetSource("uSimMarine");
    s.logAsync(d);
    CMOOSMsg t(MOOS_NOTIFY, "DEPLOY", std::string(i % 2 ? "true" : "false"), kStart + 0.01 * i);
    t.SetSource("pHelmIvP");
    s.logAsync(t);
    CMOOSMsg x(MOOS_NOTIFY, "X_STATUS", "x=" + std::to_string(i), kStart + 0.01 * i);
    x.SetSource("other");
    s.logExcluded(x);
  }
  CMOOSMsg b(MOOS_NOTIFY, "RAW", std::string("\x01\x02\x03", 3), kStart + 1);
  b.MarkAsBinary();
  b.SetSource("bin");
  s.logAsync(b);
}

std::string gunzipFile(const std::string& path) {
  std::string error;
  auto plain = gunzip(readFile(path), error);
  BOOST_TEST_REQUIRE(plain.has_value(), path << ": " << error);
  return *plain;
}

std::string afterHeader(const std::string& text, const std::string& path) {
  const std::string h = header(path);
  BOOST_TEST_REQUIRE(text.substr(0, h.size()) == h);
  return text.substr(h.size());
}

}  // namespace

BOOST_AUTO_TEST_CASE(gzip_members_round_trip_and_concatenate) {
  const std::string a(100000, 'a'), b = "second member\n";
  const std::string ga = gzipMember(a), gb = gzipMember(b);
  BOOST_TEST(ga.size() < a.size() / 50);
  BOOST_TEST(
      (static_cast<unsigned char>(ga[0]) == 0x1f && static_cast<unsigned char>(ga[1]) == 0x8b));
  std::string error;
  BOOST_TEST(gunzip(ga + gb, error).value_or("?") == a + b);
  BOOST_TEST(gunzip(gzipMember(""), error).value_or("?") == "");
}

BOOST_AUTO_TEST_CASE(damaged_or_cut_gzip_is_refused) {
  const std::string g = gzipMember(std::string(5000, 'z') + "end\n");
  std::string error;
  BOOST_TEST(!gunzip("plain text, not gzip", error).has_value());
  BOOST_TEST(!error.empty());
  std::string flipped = g;
  flipped[flipped.size() - 6] ^= 0x55;  // inside the CRC-32
  BOOST_TEST(!gunzip(flipped, error).has_value());
  // A member cut short, as a write interrupted by a kill would leave it.
  BOOST_TEST(!gunzip(g.substr(0, g.size() - 3), error).has_value());
  BOOST_TEST(!gunzip(g.substr(0, g.size() / 2), error).has_value());
}

BOOST_AUTO_TEST_CASE(compressed_files_hold_what_plain_ones_do) {
  LoggerTestDir plain_dir, gz_dir;
  LogSession plain, gz;
  std::string error;
  BOOST_REQUIRE_MESSAGE(plain.open(options(plain_dir.str(), false), kWhen, error), error);
  BOOST_REQUIRE_MESSAGE(gz.open(options(gz_dir.str(), true), kWhen, error), error);
  logTraffic(plain, 3000);
  logTraffic(gz, 3000);
  BOOST_TEST(plain.close());
  BOOST_TEST(gz.close());

  BOOST_TEST(gz.extension("alog") == "alog.gz");
  BOOST_TEST(plain.extension("alog") == "alog");
  for (const char* log : {"alog", "xlog"}) {
    const std::string gz_path = gz.filePath(std::string(log) + ".gz");
    BOOST_TEST_REQUIRE(fs::exists(gz_path));
    BOOST_TEST(!fs::exists(gz.filePath(log)));
    // The header names the file as opened, with its .gz.
    const std::string from_gz = afterHeader(gunzipFile(gz_path), gz_path);
    const std::string from_plain = afterHeader(readFile(plain.filePath(log)), plain.filePath(log));
    BOOST_TEST(from_gz.size() > 50000u);
    BOOST_TEST(from_gz == from_plain);
    BOOST_TEST(fs::file_size(gz_path) * 4 < from_plain.size());
  }
  // Not compressed: the .ylog, and the .blog the .alog's offsets point into.
  BOOST_TEST(readFile(gz.filePath("blog")) == readFile(plain.filePath("blog")));
  BOOST_TEST(readFile(gz.filePath("ylog")).rfind("%%%", 0) == 0);
  BOOST_TEST(!fs::exists(gz.filePath("ylog.gz")));
  // gzip(1) agrees that the file is complete, when it is installed.
  if (std::system("command -v gzip >/dev/null 2>&1") == 0) {
    const std::string cmd = "gzip -t '" + gz.filePath("alog.gz") + "'";
    BOOST_TEST(std::system(cmd.c_str()) == 0);
  }
}

BOOST_AUTO_TEST_CASE(compressed_log_is_valid_on_disk_while_logging) {
  LoggerTestDir dir;
  LogSessionOptions o = options(dir.str(), true);
  o.gzip_member_interval_s = 0;  // every flush is a member
  LogSession s;
  std::string error;
  BOOST_REQUIRE_MESSAGE(s.open(o, kWhen, error), error);
  const std::string path = s.filePath("alog.gz");
  logTraffic(s, 10);
  s.flush();
  BOOST_TEST_REQUIRE(s.waitWritten(10));
  const std::string first = afterHeader(gunzipFile(path), path);
  BOOST_TEST(first.find("NAV_X") != std::string::npos);
  BOOST_TEST(first.find("RAW") != std::string::npos);  // the last line of the traffic
  logTraffic(s, 5);
  s.flush();
  BOOST_TEST_REQUIRE(s.waitWritten(10));
  const std::string second = afterHeader(gunzipFile(path), path);
  BOOST_TEST(second.size() > first.size());
  BOOST_TEST(second.substr(0, first.size()) == first);
  BOOST_TEST(s.close());
  BOOST_TEST(afterHeader(gunzipFile(path), path) == second);  // close adds nothing but data
}

BOOST_AUTO_TEST_CASE(compressed_lines_wait_for_the_member_interval) {
  LoggerTestDir dir;
  LogSessionOptions o = options(dir.str(), true);
  o.gzip_member_interval_s = 3600;
  LogSession s;
  std::string error;
  BOOST_REQUIRE_MESSAGE(s.open(o, kWhen, error), error);
  const std::string path = s.filePath("alog.gz");
  logTraffic(s, 10);
  CMOOSMsg dbg(MOOS_NOTIFY, "MOOS_DEBUG", std::string("note"), kStart + 2);
  s.logSystem(dbg);
  s.flush();
  BOOST_TEST_REQUIRE(s.waitWritten(10));
  // The plain .ylog goes out at every flush; the .alog.gz holds its header only so far.
  BOOST_TEST(readFile(s.filePath("ylog")).find("note") != std::string::npos);
  BOOST_TEST(gunzipFile(path) == header(path));
  BOOST_TEST(s.close());
  BOOST_TEST(afterHeader(gunzipFile(path), path).find("NAV_X") != std::string::npos);
}
