#define BOOST_TEST_MODULE appcast
#include <boost/test/unit_test.hpp>

#include "AppCast.h"

namespace {
AppCast sample() {
  AppCast ac;
  ac.setProcName("pYourMOOSApp");
  ac.setNodeName("alpha");
  ac.setIteration(97);
  return ac;
}
const std::string kBar(67, '=');
}  // namespace

BOOST_AUTO_TEST_CASE(plain_report_layout) {
  AppCast ac = sample();
  ac.setMessages("# of good messages: 22\n# of bad  messages: 11\n");
  std::string header = ac.getHeaderLine();
  BOOST_CHECK_EQUAL(header.size(), kBar.size());
  BOOST_CHECK(header.rfind("pYourMOOSApp alpha ", 0) == 0);
  BOOST_CHECK(header.find("0/0(97)") == header.size() - 7);
  BOOST_CHECK_EQUAL(ac.getFormattedString(), kBar + "\n" + header + "\n" + kBar +
                                                 "\n# of good messages: 22\n"
                                                 "# of bad  messages: 11\n");
}

BOOST_AUTO_TEST_CASE(warnings_and_events_sections) {
  AppCast ac = sample();
  ac.addConfigWarning("m.moos:4: unknown parameter 'foobar'");
  ac.addRunWarning("Bad msg received: bricks");
  ac.addRunWarning("Bad msg received: bricks");
  ac.addEvent("first", 1.5);
  ac.addEvent("Good msg received: happyjoy", 23.09);
  ac.setMessages("status line");
  std::string text = ac.getFormattedString();
  BOOST_CHECK(ac.getHeaderLine().find("1/2(97)") != std::string::npos);
  std::string expected = kBar + "\n" + ac.getHeaderLine() + "\n" + kBar + "\n" +
                         "Configuration Warnings: 1\n"
                         "[1 of 1]: m.moos:4: unknown parameter 'foobar'\n"
                         "Runtime Warnings: 2\n"
                         "[2]: Bad msg received: bricks\n"
                         "\n"
                         "status line\n" +
                         kBar + "\nMost Recent Events (2):\n" + kBar + "\n" +
                         "[23.09]: Good msg received: happyjoy\n"
                         "[1.50]: first\n";
  BOOST_CHECK_EQUAL(text, expected);
}

BOOST_AUTO_TEST_CASE(bounded_lists) {
  AppCast ac = sample();
  ac.setMaxEvents(3);
  for (int i = 0; i < 10; ++i) ac.addEvent("e" + std::to_string(i), i);
  BOOST_REQUIRE_EQUAL(ac.getEvents().size(), 3u);
  BOOST_CHECK_EQUAL(ac.getEvents().front().text, "e9");
  BOOST_CHECK_EQUAL(ac.getEventCount(), 10u);

  ac.setMaxRunWarnings(2);
  ac.addRunWarning("a");
  ac.addRunWarning("b");
  ac.addRunWarning("c");  // list full: counted as other
  ac.addRunWarning("d");
  ac.addRunWarning("a");  // existing ones still count up
  BOOST_REQUIRE_EQUAL(ac.getRunWarnings().size(), 3u);
  BOOST_CHECK_EQUAL(ac.getRunWarnings()[0].count, 2u);
  BOOST_CHECK_EQUAL(ac.getRunWarnings()[2].text, AppCast::kOtherRunWarnings);
  BOOST_CHECK_EQUAL(ac.getRunWarnings()[2].count, 2u);
  BOOST_CHECK_EQUAL(ac.getRunWarningCount(), 5u);
  BOOST_CHECK(ac.retractRunWarning("b"));
  BOOST_CHECK(!ac.retractRunWarning("b"));
  ac.addRunWarning("e");  // room again, placed before the "other" counter
  BOOST_CHECK_EQUAL(ac.getRunWarnings()[1].text, "e");

  for (int i = 0; i < 150; ++i) ac.addConfigWarning("w");
  BOOST_CHECK_EQUAL(ac.getConfigWarningCount(), AppCast::kMaxConfigWarnings);
  ac.setMaxEvents(1000);
  BOOST_CHECK_EQUAL(ac.getMaxEvents(), AppCast::kMaxListSize);
}

BOOST_AUTO_TEST_CASE(serialisation_round_trip) {
  AppCast ac = sample();
  ac.addConfigWarning("bad = value, with commas");
  ac.addRunWarning("odd text !@# with a separator");
  ac.addRunWarning("time: 12:00");
  ac.addEvent("event one", 2.25);
  ac.addEvent("event: two", 30.5);
  ac.setMessages("line 1\nline 2 = x, y\n\nline 4 $@! end\n");
  std::string wire = ac.serialize();
  BOOST_CHECK(wire.find('\n') == std::string::npos);
  BOOST_CHECK(wire.rfind("proc=pYourMOOSApp!@#node=alpha!@#iter=97!@#", 0) == 0);
  auto back = AppCast::fromString(wire);
  BOOST_REQUIRE(back);
  BOOST_CHECK_EQUAL(back->getProcName(), "pYourMOOSApp");
  BOOST_CHECK_EQUAL(back->getNodeName(), "alpha");
  BOOST_CHECK_EQUAL(back->getIteration(), 97u);
  BOOST_CHECK_EQUAL(back->getRunWarnings()[1].text, "time: 12:00");
  BOOST_CHECK_EQUAL(back->getRunWarnings()[0].text, "odd text !@ # with a separator");
  BOOST_CHECK_EQUAL(back->getEvents()[0].text, "event: two");
  BOOST_CHECK_EQUAL(back->getEvents()[0].time, 30.5);
  BOOST_CHECK_EQUAL(back->getMessages(), "line 1\nline 2 = x, y\n\nline 4 $@ ! end\n");
  BOOST_CHECK_EQUAL(back->getEventCount(), 2u);
  // A viewer renders the same text the app printed (separators aside).
  AppCast clean = sample();
  clean.addRunWarning("w");
  clean.addEvent("e", 1);
  clean.setMessages("a\nb\n");
  BOOST_CHECK_EQUAL(AppCast::fromString(clean.serialize())->getFormattedString(),
                    clean.getFormattedString());
  BOOST_CHECK(*AppCast::fromString(clean.serialize()) == clean);
}

BOOST_AUTO_TEST_CASE(malformed_input_is_refused_without_crashing) {
  BOOST_CHECK(!AppCast::fromString(""));
  BOOST_CHECK(!AppCast::fromString("garbage"));
  BOOST_CHECK(!AppCast::fromString("proc=x"));  // no iteration
  BOOST_CHECK(!AppCast::fromString("proc=x!@#iter=abc"));
  BOOST_CHECK(!AppCast::fromString("proc=x!@#iter=1!@#rwarn=nocolon"));
  BOOST_CHECK(!AppCast::fromString("proc=x!@#iter=99999999999999999999"));
  BOOST_CHECK(AppCast::fromString("proc=x!@#iter=1!@#future_field=1!@#!@#="));
  std::string noise;
  for (int i = 0; i < 2000; ++i) noise += static_cast<char>((i * 7919) % 256);
  AppCast::fromString(noise);
  AppCast::fromString("proc=" + noise + "!@#iter=3!@#event=" + noise);
}
