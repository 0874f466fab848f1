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

  // Run warnings are kept in text order, as the original keeps them.
  ac.setMaxRunWarnings(2);
  ac.addRunWarning("b");
  ac.addRunWarning("a");
  ac.addRunWarning("c");  // list full: counted as other
  ac.addRunWarning("d");
  ac.addRunWarning("a");  // existing ones still count up
  auto warnings = ac.getRunWarnings();
  BOOST_REQUIRE_EQUAL(warnings.size(), 3u);
  BOOST_CHECK_EQUAL(warnings[0].text, AppCast::kOtherRunWarnings);
  BOOST_CHECK_EQUAL(warnings[0].count, 2u);
  BOOST_CHECK_EQUAL(warnings[1].text, "a");
  BOOST_CHECK_EQUAL(warnings[1].count, 2u);
  BOOST_CHECK_EQUAL(ac.getRunWarningCount(), 5u);
  BOOST_CHECK(ac.retractRunWarning("b"));
  BOOST_CHECK(!ac.retractRunWarning("b"));
  BOOST_CHECK_EQUAL(ac.getRunWarningCount(), 4u);
  ac.addRunWarning("e");  // room again
  BOOST_CHECK_EQUAL(ac.getRunWarnings()[2].text, "e");

  for (int i = 0; i < 150; ++i) ac.addConfigWarning("w");
  BOOST_CHECK_EQUAL(ac.getConfigWarningCount(), AppCast::kMaxConfigWarnings);
  ac.setMaxEvents(1000);
  BOOST_CHECK_EQUAL(ac.getMaxEvents(), AppCast::kMaxListSize);
}

// The original's form: fixed fields joined by !@#, list items by !@, empty fields for
// empty lists, events oldest first.
BOOST_AUTO_TEST_CASE(wire_form_is_the_originals) {
  AppCast ac = sample();
  ac.setMessages("Frequency:19.469\nSpeed Factor:    20\n\nPID Settings: \n");
  BOOST_CHECK_EQUAL(ac.serialize(),
                    "proc=pYourMOOSApp!@#iter=97!@#node=alpha!@#iter=97!@#messages="
                    "Frequency:19.469!@Speed Factor:    20!@!@PID Settings: !@"
                    "!@#!@#events_total=0!@#!@#run_warning_total=0!@#");

  ac.addConfigWarning("Unhandled config line: foobar=abracadabra");
  ac.addConfigWarning("second");
  ac.addEvent("Noted to be present: [pLogger]", 0.001);
  ac.addEvent("var=MOOS_MANUAL_OVERRIDE:matter=true, skew=0.12", 35.031);
  ac.addRunWarning("pMarinePID is deprecated.");
  ac.addRunWarning("The supported alternative is: pMarinePIDV22");
  ac.addRunWarning("Set deprecated_ok = true to silence deprecation warning.");
  ac.addRunWarning("pMarinePID is deprecated.");
  ac.setMessages("one line");
  BOOST_CHECK_EQUAL(ac.serialize(),
                    "proc=pYourMOOSApp!@#iter=97!@#node=alpha!@#iter=97!@#messages=one line"
                    "!@#config_warnings=Unhandled config line: foobar=abracadabra!@second"
                    "!@#events_total=2!@#events=[0.00]: Noted to be present: [pLogger]"
                    "!@[35.03]: var=MOOS_MANUAL_OVERRIDE:matter=true, skew=0.12"
                    "!@#run_warning_total=4!@#run_warnings="
                    "1:Set deprecated_ok = true to silence deprecation warning."
                    "!@1:The supported alternative is: pMarinePIDV22!@2:pMarinePID is deprecated.");
}

BOOST_AUTO_TEST_CASE(serialisation_round_trip) {
  AppCast ac = sample();
  ac.addConfigWarning("bad = value, with commas");
  ac.addRunWarning("time: 12:00");
  ac.addRunWarning("time: 12:00");
  ac.addEvent("event one", 2.25);
  ac.addEvent("event: two", 30.5);
  ac.addEvent("before the clock started", -3);
  ac.setMessages("line 1\nline 2 = x, y\n\n  indented: 4\n");
  std::string wire = ac.serialize();
  BOOST_CHECK(wire.find('\n') == std::string::npos);
  auto back = AppCast::fromString(wire);
  BOOST_REQUIRE(back);
  BOOST_CHECK(*back == ac);
  BOOST_CHECK_EQUAL(back->serialize(), wire);
  BOOST_CHECK_EQUAL(back->getRunWarnings()[0].count, 2u);
  BOOST_CHECK(!back->getEvents()[0].time);  // the event without a time
  BOOST_CHECK(back->getEvents()[1].time == 30.5);
  // A viewer renders the same text the app printed.
  BOOST_CHECK_EQUAL(back->getFormattedString(), ac.getFormattedString());
  BOOST_CHECK(ac.getFormattedString().find("\nbefore the clock started\n") != std::string::npos);
}

// The original writes separators inside texts as they are, which cuts the appcast short
// in every viewer (the guide's own "# of good messages" lines would). Ours keep them apart.
BOOST_AUTO_TEST_CASE(texts_holding_separators_stay_in_their_field) {
  AppCast ac = sample();
  ac.setMessages("# of good messages: 22\n# of bad  messages: 11\nodd !@# text, a!@b\n");
  ac.addRunWarning("#hash first");
  ac.addRunWarning("x!@#y");
  ac.addEvent("#tagged", 1);
  auto back = AppCast::fromString(ac.serialize());
  BOOST_REQUIRE(back);
  BOOST_CHECK_EQUAL(back->getMessages(),
                    "# of good messages: 22\n # of bad  messages: 11\nodd ! @# text, a! @b\n");
  BOOST_REQUIRE_EQUAL(back->getRunWarnings().size(), 2u);
  BOOST_CHECK_EQUAL(back->getRunWarnings()[1].text, "x! @#y");
  BOOST_CHECK_EQUAL(back->getEvents()[0].text, "#tagged");
  BOOST_CHECK_EQUAL(back->getRunWarningCount(), 2u);
}

BOOST_AUTO_TEST_CASE(malformed_input_is_refused_without_crashing) {
  BOOST_CHECK(!AppCast::fromString(""));
  BOOST_CHECK(!AppCast::fromString("garbage"));
  BOOST_CHECK(!AppCast::fromString("proc=x"));  // no iteration
  BOOST_CHECK(!AppCast::fromString("proc=x!@#iter=abc"));
  BOOST_CHECK(!AppCast::fromString("proc=x!@#iter=1!@#run_warnings=nocolon"));
  BOOST_CHECK(!AppCast::fromString("proc=x!@#iter=1!@#events_total=-1"));
  BOOST_CHECK(!AppCast::fromString("proc=x!@#iter=99999999999999999999"));
  BOOST_CHECK(AppCast::fromString("proc=x!@#iter=1!@#future_field=1!@#!@#="));
  std::string noise;
  for (int i = 0; i < 2000; ++i) noise += static_cast<char>((i * 7919) % 256);
  AppCast::fromString(noise);
  AppCast::fromString("proc=" + noise + "!@#iter=3!@#events=" + noise);
  AppCast::fromString("proc=p!@#iter=3!@#events=[" + noise + "!@[1.5]: !@[]: x");
}
