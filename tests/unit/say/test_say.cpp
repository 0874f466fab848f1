// iSay (users guide ch. 64): SAY_MOOS requests, the priority queue of 64.5 (Listing 64.18's
// fives jump the queue), the pacing of min_utter_interval, the commands, and the app through
// InProcessComms speaking through a stand-in program that writes down what it is given.
#include <sys/stat.h>

#include <boost/test/unit_test.hpp>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "AppUnitTest.h"
#include "ISay.h"
#include "InProcessComms.h"
#include "MOOSDBProcess.h"
#include "MissionFile.h"
#include "SpeechCommand.h"
#include "UtterPacing.h"
#include "UtterQueue.h"

using moos::test::contains;

namespace {
Utterance utt(const std::string& request) {
  std::string why;
  auto u = Utterance::parse(request, why);
  BOOST_REQUIRE_MESSAGE(u, why);
  return *u;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A speech program that appends its arguments, one line per call, to `log`.
struct StandInSpeaker {
  StandInSpeaker()
      : log(moos::test::writeTempFile("", ".said")),
        program(moos::test::writeTempFile("#!/bin/sh\necho \"$*\" >> " + log + "\n", ".sh")) {
    ::chmod(program.c_str(), 0755);
  }
  ~StandInSpeaker() {
    std::remove(log.c_str());
    std::remove(program.c_str());
  }
  std::string log, program;
};
}  // namespace

BOOST_AUTO_TEST_CASE(requests_of_the_guide_parse) {
  Utterance u = utt("say={hello world}, priority=100, voice=Albert, rate=250, source=henry");
  BOOST_TEST(u.text == "hello world");
  BOOST_TEST(u.priority == 100.0);
  BOOST_TEST(u.voice == "Albert");
  BOOST_TEST(*u.rate == 250.0);
  BOOST_TEST(u.source == "henry");
  BOOST_TEST(utt("file=file.wav").file == "file.wav");
  BOOST_TEST(utt("hello").text == "hello");  // uPokeDB SAY_MOOS=hello
  BOOST_TEST(utt("say={one, two}").text == "one, two");
  BOOST_TEST(utt("say={five},priority=top").top);
  std::string why;
  BOOST_TEST(!Utterance::parse("say={x},priority=high", why));
  BOOST_TEST(!Utterance::parse("say={x},file=y.wav", why));
  BOOST_TEST(!Utterance::parse("say={x},colour=red", why));
  BOOST_TEST(!Utterance::parse("  ", why));
}

// Listing 64.18: one..nine, the five with priority 100, while one is being spoken.
BOOST_AUTO_TEST_CASE(higher_priority_first_equal_in_order_top_latest_first) {
  UtterQueue q;
  for (const char* r :
       {"say={two}", "say={three},source=james", "say={four}", "say={five},priority=100",
        "say={six}", "say={now},priority=top", "say={now2},priority=top", "say={low},priority=-1"})
    BOOST_REQUIRE(q.push(utt(r)));
  std::vector<std::string> order;
  while (auto u = q.pop()) order.push_back(u->text);
  BOOST_TEST(order == (std::vector<std::string>{"now2", "now", "five", "two", "three", "four",
                                                "six", "low"}),
             boost::test_tools::per_element());
  UtterQueue small(2);
  BOOST_TEST(small.push(utt("a")));
  BOOST_TEST(small.push(utt("b")));
  BOOST_TEST(!small.push(utt("c")));
}

BOOST_AUTO_TEST_CASE(pacing_waits_for_the_end_or_the_start) {
  UtterPacing end;
  end.configure(1, IntervalPolicy::FromEnd);
  BOOST_TEST(end.ready(0));
  end.started(0);
  BOOST_TEST(!end.ready(5));  // still speaking
  end.ended(3);
  BOOST_TEST(!end.ready(3.9));
  BOOST_TEST(end.ready(4));
  UtterPacing start;
  start.configure(1, IntervalPolicy::FromStart);
  start.started(0);
  start.ended(0.4);
  BOOST_TEST(!start.ready(0.9));
  BOOST_TEST(start.ready(1.0));
  BOOST_TEST((parseIntervalPolicy("FROM_START") == IntervalPolicy::FromStart));
  BOOST_TEST(!parseIntervalPolicy("whenever"));
}

BOOST_AUTO_TEST_CASE(commands_for_speech_and_audio_files) {
  SpeechSettings s;
  std::string why;
  BOOST_TEST(*speechCommand(utt("say={hello world},rate=250"), s, why) ==
             (std::vector<std::string>{"espeak-ng", "-s", "250", "hello world"}));
  s.default_voice = "en-us";
  BOOST_TEST(*speechCommand(utt("hi"), s, why) ==
             (std::vector<std::string>{"espeak-ng", "-s", "200", "-v", "en-us", "hi"}));
  s.os_mode = OsMode::Osx;
  BOOST_TEST(*speechCommand(utt("say={hi},voice=Albert"), s, why) ==
             (std::vector<std::string>{"say", "-r", "200", "-v", "Albert", "hi"}));
  BOOST_TEST(!speechCommand(utt("file=nowhere.wav"), s, why));
  BOOST_TEST(why == "audio file not found: nowhere.wav");
  const std::string wav = moos::test::writeTempFile("RIFF", ".wav");
  const std::string dir = wav.substr(0, wav.rfind('/'));
  s.audio_dirs = {dir};
  BOOST_TEST(*speechCommand(utt("file=" + wav.substr(dir.size() + 1)), s, why) ==
             (std::vector<std::string>{"aplay", wav}));
  std::remove(wav.c_str());
  BOOST_TEST(findProgram("sh").has_value());
  BOOST_TEST(!findProgram("no-such-speech-program").has_value());
}

// Through the app: a stand-in speaker, the five first, SAY_FILTER hold and ignore.
BOOST_AUTO_TEST_CASE(app_speaks_through_the_stand_in_by_priority) {
  StandInSpeaker speaker;
  ISay app;
  InProcessComms comms("iSay", "alpha");
  BOOST_REQUIRE(
      app.StartUp("iSay",
                  MissionFile::fromString(
                      moos::test::blockMission("iSay",
                                               "  AppTick = 50\n  min_utter_interval = 0\n"
                                               "  interval_policy = from_end\n  volume = soft\n"
                                               "  speech_command = " +
                                                   speaker.program + "\n"),
                      "s.moos"),
                  comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 0u, moos::test::appcastText(app));
  comms.Connect();
  comms.Deliver("SAY_FILTER", "hold");
  comms.Deliver("SAY_MOOS", "say={one}", "uTimerScript");
  comms.Deliver("SAY_MOOS", "say={three},source=james", "uTimerScript");
  comms.Deliver("SAY_MOOS", "say={five},priority=100", "uTimerScript");
  app.Step();
  BOOST_TEST(contains(moos::test::appcastText(app), "Utter Queue Size: 3"));
  comms.Deliver("SAY_FILTER", "none");
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (slurp(speaker.log) != "-s 200 five\n-s 200 one\n-s 200 three\n" &&
         std::chrono::steady_clock::now() < end)
    app.Step();
  BOOST_TEST(slurp(speaker.log) == "-s 200 five\n-s 200 one\n-s 200 three\n");
  const std::string text = moos::test::appcastText(app);
  BOOST_TEST(contains(text, "james"), text);
  BOOST_TEST(contains(text, "alpha:uTimerScript"), text);  // community:app by default
  BOOST_TEST(contains(text, "Say:five"), text);
  BOOST_TEST(contains(text, "Utter Rec'd:say={five},priority=100"), text);

  comms.Deliver("SAY_FILTER", "ignore");
  comms.Deliver("SAY_MOOS", "say={muted}");
  const auto later = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!contains(moos::test::appcastText(app), "Ignored:muted") &&
         std::chrono::steady_clock::now() < later)
    app.Step();
  BOOST_TEST(contains(moos::test::appcastText(app), "Utter Queue Size: 0"));
  BOOST_TEST(!contains(slurp(speaker.log), "muted"));
}

// No speech program: a clear warning, and the queue still drains (nothing is spoken).
BOOST_AUTO_TEST_CASE(without_the_speech_program_it_warns_and_does_nothing) {
  ISay app;
  InProcessComms comms("iSay", "alpha");
  BOOST_REQUIRE(app.StartUp(
      "iSay",
      MissionFile::fromString(moos::test::blockMission("iSay",
                                                       "  min_utter_interval = 0\n"
                                                       "  speech_command = no-such-speech-program\n"
                                                       "  os_mode = sometimes\n"),
                              "n.moos"),
      comms));
  const std::string text = moos::test::appcastText(app);
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 2u, text);
  BOOST_TEST(contains(text, "no-such-speech-program not found"), text);
  comms.Connect();
  comms.Deliver("SAY_MOOS", "hello");
  app.Step();
  BOOST_TEST(contains(moos::test::appcastText(app), "Not spoken (no speech program):hello"));
}
