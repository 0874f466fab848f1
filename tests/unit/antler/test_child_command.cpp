#include <boost/test/unit_test.hpp>

#include "ChildCommand.h"

namespace {

AntlerConfig configOf(const std::string& block) {
  MissionFile m = MissionFile::fromString("ProcessConfig = ANTLER\n{\n" + block + "}\n", "m.moos");
  return AntlerConfig::fromMission(m).value();
}

std::string joined(const ChildCommand& c) {
  std::string s = c.program;
  for (const std::string& a : c.args) s += " [" + a + "]";
  return s;
}

}  // namespace

BOOST_AUTO_TEST_CASE(spec_examples) {
  AntlerConfig c = configOf(
      "Run = MOOSDB @ NewConsole = false\n"
      "Run = pShare @ NewConsole = false ~ pShare_2\n"
      "Run = pHelmIvP @ NewConsole = true, ExtraProcessParams=HParams\n"
      "HParams=--alias=pHelmIvP_Standby\n"
      "Run = /opt/moos/bin/pFoo @ InhibitMOOSParams=true\n");
  const auto& l = c.launches;
  BOOST_CHECK_EQUAL(joined(childCommand(l[0], programName(l[0], c), "targ_abe.moos")),
                    "MOOSDB [targ_abe.moos] [MOOSDB]");
  BOOST_CHECK_EQUAL(joined(childCommand(l[1], programName(l[1], c), "targ_abe.moos")),
                    "pShare [targ_abe.moos] [pShare_2]");
  BOOST_CHECK_EQUAL(joined(childCommand(l[2], programName(l[2], c), "kilo.moos")),
                    "pHelmIvP [kilo.moos] [pHelmIvP] [--alias=pHelmIvP_Standby]");
  BOOST_CHECK_EQUAL(joined(childCommand(l[3], programName(l[3], c), "kilo.moos")),
                    "/opt/moos/bin/pFoo");
}

BOOST_AUTO_TEST_CASE(program_paths) {
  AntlerConfig c = configOf(
      "ExecutablePath = /usr/local/moos\n"
      "Run = pA\n"
      "Run = pB @ PATH = /elsewhere\n"
      "Run = pC @ path = system\n");
  BOOST_CHECK_EQUAL(programName(c.launches[0], c), "/usr/local/moos/pA");
  BOOST_CHECK_EQUAL(programName(c.launches[1], c), "/elsewhere/pB");
  BOOST_CHECK_EQUAL(programName(c.launches[2], c), "pC");
}

BOOST_AUTO_TEST_CASE(xterm_forms) {
  AntlerConfig c = configOf(
      "Run = MOOSDB @ NewConsole = true\n"
      "Run = pHelmIvP @ NewConsole = true ~ helm\n"
      "Run = iRemote @ NewConsole = true, XConfig = XR\n"
      "XR = -geometry 10x10+0+0, -T remote control\n");
  const auto& l = c.launches;
  BOOST_CHECK_EQUAL(joined(xtermCommand(l[0], "/bin/MOOSDB", "a.moos", 0)),
                    "xterm [-geometry] [80x12+2+0] [+sb] [-fg] [#FFFFFF] [-bg] [#003300] [-T] "
                    "[MOOSDB as MOOSName \"MOOSDB\"] [-e] [/bin/MOOSDB] [a.moos] [MOOSDB]");
  BOOST_CHECK_EQUAL(joined(xtermCommand(l[1], "/bin/pHelmIvP", "a.moos", 3)),
                    "xterm [-geometry] [80x12+2+150] [+sb] [-fg] [#000000] [-bg] [#DDDDFF] [-T] "
                    "[pHelmIvP as MOOSName \"helm\"] [-e] [/bin/pHelmIvP] [a.moos] [helm]");
  BOOST_CHECK_EQUAL(joined(xtermCommand(l[2], "/bin/iRemote", "a.moos", 1)),
                    "xterm [-geometry 10x10+0+0] [-T remote control] [-e] [/bin/iRemote] [a.moos] "
                    "[iRemote]");
}
