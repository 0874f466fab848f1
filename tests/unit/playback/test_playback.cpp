// uPlayback's pieces on logs written here: entries come in time order (a small disorder
// reordered), filtered by variable and source, from a seek time, binary values from the
// .blog; the clock's pace, pause and speed; commands; and a session on a test clock.
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "MBUtils.h"
#include "PlaybackCommand.h"
#include "PlaybackSession.h"

namespace fs = std::filesystem;

namespace {

struct LogFile {
  explicit LogFile(const std::string& body) {
    char tmpl[] = "/tmp/playback_test.XXXXXX";
    dir = ::mkdtemp(tmpl);
    path = dir + "/t.alog";
    std::ofstream(path) << "%% LOGSTART   1000\n" << body;
  }
  ~LogFile() { fs::remove_all(dir); }
  std::string dir, path;
};

const char* kLog =
    "0.50 DEPLOY pAutoPoke true \n"
    "1.00 NAV_X uSimMarineV22 10 \n"
    "1.00 NAV_Y uSimMarineV22 -5 \n"
    "0.90 WPT_HIT pHelmIvP:12:survey 60,-40 \n"  // logged late, stamped earlier
    "2.00 NAV_X uSimMarineV22 11.5 \n"
    "3.00 NAV_X uSimMarineV22 13 \n";

std::vector<std::string> drain(PlaybackReader& r) {
  std::vector<std::string> out;
  PlaybackEntry e;
  while (r.next(e)) out.push_back(e.var + "@" + doubleToStringX(e.time, 2));
  return out;
}

}  // namespace

BOOST_AUTO_TEST_CASE(entries_in_time_order_with_their_sources_and_types) {
  LogFile log(kLog);
  PlaybackReader r;
  BOOST_REQUIRE(r.open(log.path, {}));
  PlaybackEntry e;
  BOOST_REQUIRE(r.next(e));
  BOOST_TEST(e.var == "DEPLOY");
  BOOST_TEST(!e.numeric);
  BOOST_TEST(e.value == "true");  // without the blank pLogger writes after it
  BOOST_REQUIRE(r.next(e));
  BOOST_TEST(e.var == "WPT_HIT");
  BOOST_TEST(e.src == "pHelmIvP");
  BOOST_TEST(e.aux == "12:survey");
  BOOST_REQUIRE(r.next(e));
  BOOST_TEST(e.var == "NAV_X");
  BOOST_TEST(e.numeric);
  BOOST_TEST(e.number == 10.0);
  BOOST_TEST(r.logStart().value_or(0) == 1000.0);
  BOOST_TEST(drain(r) == (std::vector<std::string>{"NAV_Y@1", "NAV_X@2", "NAV_X@3"}));
}

BOOST_AUTO_TEST_CASE(filters_by_variable_and_source_and_seeks) {
  LogFile log(kLog);
  PlaybackReader r;
  PlaybackFilter f;
  f.vars = {"NAV_*", "WPT_HIT"};
  f.novars = {"NAV_Y"};
  f.nosrcs = {"pHelm*"};
  BOOST_REQUIRE(r.open(log.path, f));
  BOOST_TEST(drain(r) == (std::vector<std::string>{"NAV_X@1", "NAV_X@2", "NAV_X@3"}));
  BOOST_REQUIRE(r.seek(1.5));
  BOOST_TEST(drain(r) == (std::vector<std::string>{"NAV_X@2", "NAV_X@3"}));
  PlaybackReader only;
  PlaybackFilter by_src;
  by_src.srcs = {"pAutoPoke"};
  BOOST_REQUIRE(only.open(log.path, by_src));
  BOOST_TEST(drain(only) == std::vector<std::string>{"DEPLOY@0.5"});
}

BOOST_AUTO_TEST_CASE(binary_values_come_from_the_blog) {
  LogFile log(
      "1.0 IMAGE pCamera <MOOS_BINARY>File=t.blog,Offset=3,Bytes=4</MOOS_BINARY>\n"
      "2.0 IMAGE pCamera <MOOS_BINARY>File=missing.blog,Offset=0,Bytes=4</MOOS_BINARY>\n");
  std::ofstream(log.dir + "/t.blog", std::ios::binary) << std::string("abc\x01\x02\0x", 8);
  PlaybackReader r;
  BOOST_REQUIRE(r.open(log.path, {}));
  PlaybackEntry e;
  BOOST_REQUIRE(r.next(e));
  BOOST_TEST(e.binary);
  BOOST_TEST(e.value == std::string("\x01\x02\0x", 4));
  BOOST_TEST(!r.next(e));  // no .blog to read it from: not replayed
}

BOOST_AUTO_TEST_CASE(the_clock) {
  PlaybackClock c;
  c.start(100, 5000, 10);
  BOOST_TEST(c.logNow(5001) == 110.0);
  BOOST_TEST(c.wallAt(130, 5001) == 5003.0);
  BOOST_TEST(c.wallAt(90, 5001) == 5001.0);  // already due
  c.pause(5002);
  BOOST_TEST(c.logNow(5100) == 120.0);
  BOOST_TEST(std::isinf(c.wallAt(121, 5100)));
  c.resume(5100);
  BOOST_TEST(c.logNow(5101) == 130.0);
  c.setSpeed(1, 5101);
  BOOST_TEST(c.logNow(5103) == 132.0);
  c.setSpeed(0, 5103);
  BOOST_TEST(c.wallAt(1e9, 5104) == 5104.0);  // as fast as possible: all due
}

BOOST_AUTO_TEST_CASE(commands) {
  using K = PlaybackCommand::Kind;
  BOOST_TEST((PlaybackCommand::parse("p")->kind == K::Toggle));
  BOOST_TEST((PlaybackCommand::parse(" ")->kind == K::Toggle));
  BOOST_TEST((PlaybackCommand::parse("STEP")->kind == K::Step));
  BOOST_TEST((PlaybackCommand::parse("speed=2.5")->kind == K::Speed));
  BOOST_TEST(PlaybackCommand::parse("speed=2.5")->value == 2.5);
  BOOST_TEST(PlaybackCommand::parse("seek=120")->value == 120.0);
  BOOST_TEST(!PlaybackCommand::parse("seek=soon"));
  BOOST_TEST(!PlaybackCommand::parse("fly"));
}

BOOST_AUTO_TEST_CASE(a_session_on_a_test_clock) {
  LogFile log(kLog);
  PlaybackReader r;
  BOOST_REQUIRE(r.open(log.path, {}));
  std::vector<std::string> seen;
  PlaybackOptions o;
  o.speed = 2;
  o.start = 0.75;
  PlaybackSession s(
      r, o, [&](const PlaybackEntry& e) { seen.push_back(e.var); },
      [&](double t) { seen.push_back("T" + doubleToStringX(t, 2)); }, 100);
  // At 2x from log time 0.75: WPT_HIT (0.9) due at 100.075, the 1.0 pair at 100.125.
  BOOST_TEST(s.advance(100) == 100.075, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(seen.empty());
  BOOST_TEST(s.advance(100.125) == 100.625);
  BOOST_TEST(seen == (std::vector<std::string>{"T1", "WPT_HIT", "NAV_X", "NAV_Y"}));
  s.command(*PlaybackCommand::parse("pause"), 100.2);
  BOOST_TEST(std::isinf(s.advance(105)));
  s.command(*PlaybackCommand::parse("step"), 105);
  s.advance(105);
  BOOST_TEST(seen.back() == "NAV_X");  // the 2.0 instant alone
  BOOST_TEST(s.position() == 2.0);
  BOOST_TEST(s.paused());
  s.command(*PlaybackCommand::parse("seek=0"), 106);
  s.command(*PlaybackCommand::parse("speed=0"), 106);
  s.command(*PlaybackCommand::parse("resume"), 106);
  seen.clear();
  s.advance(106);  // as fast as possible: the whole log again
  BOOST_TEST(seen.size() == 7u);
  BOOST_TEST(seen.front() == "T3");
  BOOST_TEST(s.done());
  BOOST_TEST(s.posted() == 10u);
}

BOOST_AUTO_TEST_CASE(the_end_time_stops_it) {
  LogFile log(kLog);
  PlaybackReader r;
  BOOST_REQUIRE(r.open(log.path, {}));
  PlaybackOptions o;
  o.speed = 0;
  o.end = 1.0;
  size_t n = 0;
  PlaybackSession s(
      r, o, [&](const PlaybackEntry&) { ++n; }, [](double) {}, 0);
  s.advance(0);
  BOOST_TEST(n == 4u);
  BOOST_TEST(s.done());
}
