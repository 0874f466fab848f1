#include <boost/test/unit_test.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "AlogFormat.h"
#include "LogSession.h"
#include "LoggerTestDir.h"

namespace {

constexpr std::time_t kWhen = 1785954175;  // 2026-08-05 18:22:55 UTC
constexpr double kStart = 1000.0;

LogSessionOptions baseOptions(const std::string& parent) {
  return sessionOptions("LOG_ABE", parent, kStart);
}

std::string header(const std::string& path) { return banner(path, kStart); }

CMOOSMsg msg(const std::string& key, const std::string& value, double since_start) {
  CMOOSMsg m(MOOS_NOTIFY, key, value, kStart + since_start);
  m.SetSource("src");
  return m;
}

}  // namespace

BOOST_AUTO_TEST_CASE(folder_files_headers_and_lines) {
  LoggerTestDir dir;
  LogSession s;
  std::string error;
  BOOST_REQUIRE_MESSAGE(s.open(baseOptions(dir.str()), kWhen, error), error);
  const std::string root = "LOG_ABE_5_8_2026_____18_22_55";
  BOOST_TEST(s.root() == root);
  BOOST_TEST(s.folder() == dir.str() + "/" + root);
  const std::string alog = s.filePath("alog");
  BOOST_TEST(alog == s.folder() + "/" + root + ".alog");
  // Headers are on disk as soon as open() returns.
  BOOST_TEST(readFile(alog) == header(alog));
  BOOST_TEST(std::filesystem::exists(s.filePath("blog")));
  BOOST_TEST(readFile(s.filePath("ylog")) == header(s.filePath("ylog")));
  BOOST_TEST(!std::filesystem::exists(s.filePath("xlog")));
  BOOST_TEST(!std::filesystem::exists(s.filePath("slog")));

  s.logAsync(msg("A", "one", 1));
  CMOOSMsg d(MOOS_NOTIFY, "B", 2.5, kStart + 2);
  d.SetSource("src");
  s.logAsync(d);
  CMOOSMsg dbg = msg("MOOS_DEBUG", "note", 3);
  s.logSystem(dbg);
  BOOST_TEST(s.close());
  BOOST_TEST(readFile(alog) ==
             header(alog) +
                 "1.00000         A                    src             one \n"
                 "2.00000         B                    src             2.50000      \n");
  BOOST_TEST(readFile(s.filePath("ylog")).find("3          MOOS_DEBUG") != std::string::npos);
  BOOST_TEST(s.linesLogged() == 2u);
}

BOOST_AUTO_TEST_CASE(mission_file_copy_and_binary) {
  LoggerTestDir dir;
  const std::string mission = dir.str() + "/alpha.moos";
  std::ofstream(mission) << "ServerPort = 9000\nCommunity = alpha";  // no final newline
  LogSessionOptions o = baseOptions(dir.str());
  o.mission_file = mission;
  o.time_stamp = false;
  LogSession s;
  std::string error;
  BOOST_REQUIRE_MESSAGE(s.open(o, kWhen, error), error);
  BOOST_TEST(s.folder() == dir.str() + "/LOG_ABE");
  const std::string copy = s.filePath("_moos");
  BOOST_TEST(readFile(copy) == header(copy) + "ServerPort = 9000\nCommunity = alpha\n\n");

  const std::string payload("\x01\x02\x00\x03", 4);
  CMOOSMsg b(MOOS_NOTIFY, "BIN", payload.data(), payload.size(), kStart + 1);
  b.SetSource("src");
  s.logAsync(b);
  s.logAsync(b);
  BOOST_TEST(s.close());
  const std::string blog = readFile(s.filePath("blog"));
  const std::string prefix = "1.00000         BIN                  src             ";
  BOOST_TEST(blog == prefix + payload + "\n" + prefix + payload + "\n");
  const std::string alog = readFile(s.filePath("alog"));
  BOOST_TEST(alog.find("<MOOS_BINARY>File=LOG_ABE.blog,Offset=" + std::to_string(prefix.size()) +
                       ",Bytes=4</MOOS_BINARY>\n") != std::string::npos);
  const size_t second = 2 * prefix.size() + payload.size() + 1;
  BOOST_TEST(alog.find("Offset=" + std::to_string(second) + ",") != std::string::npos);
  // The offsets really point at the payloads.
  BOOST_TEST(blog.substr(second, 4) == payload);
}

BOOST_AUTO_TEST_CASE(exclusion_and_sync_logs) {
  LoggerTestDir dir;
  LogSessionOptions o = baseOptions(dir.str());
  o.exclusion_log = true;
  o.sync_log = true;
  o.sync_vars = {"NAV_X"};
  LogSession s;
  std::string error;
  BOOST_REQUIRE_MESSAGE(s.open(o, kWhen, error), error);
  s.logExcluded(msg("X_STATUS", "ok", 1));
  CMOOSMsg x(MOOS_NOTIFY, "NAV_X", 4.0, kStart + 1);
  s.noteSync(x);
  s.writeSyncRowIfDue(kStart + 0.5, 1.0);  // not due yet
  s.writeSyncRowIfDue(kStart + 1.0, 1.0);
  BOOST_TEST(s.close());
  BOOST_TEST(readFile(s.filePath("xlog")) ==
             header(s.filePath("xlog")) +
                 "1.00000         X_STATUS             src             ok \n");
  const std::string slog = readFile(s.filePath("slog"));
  BOOST_TEST(slog.find("%%   (2) NAV_X\n") != std::string::npos);
  BOOST_TEST(slog.find("\n1                  4                  \n") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(unwritable_place_fails_at_open) {
  LoggerTestDir dir;
  const auto old_cwd = std::filesystem::current_path();
  std::filesystem::current_path(dir.path);
  std::ofstream("LOG_ABE") << "a file where the folder should go";
  LogSessionOptions o = baseOptions("no_such_parent");
  o.time_stamp = false;
  LogSession s;
  std::string error;
  const bool opened = s.open(o, kWhen, error);
  std::filesystem::current_path(old_cwd);
  BOOST_TEST(!opened);
  BOOST_TEST(!s.isOpen());
  BOOST_TEST(error.find("Failed to create a logging directory") != std::string::npos);
  s.logAsync(msg("A", "ignored", 1));  // harmless when not open
  BOOST_TEST(s.close());
}

BOOST_AUTO_TEST_CASE(large_buffers_are_handed_off_before_flush) {
  LoggerTestDir dir;
  LogSessionOptions o = baseOptions(dir.str());
  o.handoff_bytes = 1024;
  LogSession s;
  std::string error;
  BOOST_REQUIRE_MESSAGE(s.open(o, kWhen, error), error);
  for (int i = 0; i < 100; ++i) s.logAsync(msg("A", "some value", i));
  // No flush() yet, but most of it has gone to the writer already.
  for (int i = 0; i < 100 && readFile(s.filePath("alog")).size() < 5000; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  BOOST_TEST(readFile(s.filePath("alog")).size() > 5000u);
  BOOST_TEST(s.close());
}
