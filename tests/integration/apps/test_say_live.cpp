// iSay against a real MOOSDB at warp 10 (guide 64.8's uTimerScript example, shortened):
// requests posted while one utterance is being spoken queue up, the priority-100 "five"
// jumps ahead, and utterances start at least min_utter_interval after the last one ended.
// A stand-in speech program records what it is asked to say; no sound device is needed.
#include <sys/stat.h>

#include <boost/test/unit_test.hpp>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "LiveMission.h"
#include "MOOSTime.h"
#include "TestProcess.h"

using namespace moos::test;

namespace {
std::vector<std::string> lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}
}  // namespace

BOOST_AUTO_TEST_CASE(queued_utterances_are_spoken_by_priority_and_paced) {
  constexpr double kWarp = 10;
  const std::string said = writeTempFile("", ".said");
  // Each utterance "takes" 0.05 s; the time of each is written too.
  const std::string speaker =
      writeTempFile("#!/bin/sh\nsleep 0.05\necho \"$(date +%s.%N) $*\" >> " + said + "\n", ".sh");
  ::chmod(speaker.c_str(), 0755);
  MOOSDBProcess db({"--moos_time_warp=10"}, "Community = alpha\n");
  SetMOOSTimeWarp(kWarp);
  LiveMission mission(db, kWarp,
                      "ProcessConfig = iSay\n{\n  AppTick = 4\n  CommsTick = 4\n"
                      "  min_utter_interval = 2\n  interval_policy = from_end\n"
                      "  default_rate = 180\n  speech_command = " +
                          speaker + "\n}\n");
  Observer obs(db.port(), "uTimerScript", {"APPCAST"});
  TestProcess app("iSay", {mission.path});
  BOOST_REQUIRE(obs.waitFor([&] { return !obs.on("APPCAST").empty(); }, 20));
  obs.client().notify("SAY_MOOS", "say={one}");
  BOOST_REQUIRE(obs.waitFor([&] { return lines(said).size() >= 1; }, 20));
  // The rest arrive within one's min_utter_interval (0.2 s real), so they queue up.
  obs.client().notify("SAY_MOOS", "say={two}");
  obs.client().notify("SAY_MOOS", "say={three},source=james");
  obs.client().notify("SAY_MOOS", "say={five},priority=100");
  BOOST_REQUIRE(obs.waitFor([&] { return lines(said).size() >= 4; }, 20));
  std::vector<std::string> words;
  std::vector<double> times;
  for (const std::string& l : lines(said)) {
    times.push_back(std::stod(l.substr(0, l.find(' '))));
    words.push_back(l.substr(l.find(' ') + 1));
  }
  BOOST_TEST(words[0] == "-s 180 one");
  BOOST_TEST(words[1] == "-s 180 five");
  BOOST_TEST(words[2] == "-s 180 two");
  BOOST_TEST(words[3] == "-s 180 three");
  // 2 s of MOOS time is 0.2 s of real time between one's end and the next start.
  for (size_t i = 1; i < times.size(); ++i) BOOST_TEST(times[i] - times[i - 1] >= 0.2);
  std::remove(said.c_str());
  std::remove(speaker.c_str());
}
