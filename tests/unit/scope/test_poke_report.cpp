#include <boost/test/unit_test.hpp>

#include "PokeReport.h"

namespace {
CMOOSMsg entry(const std::string& var, const std::string& value, const std::string& src,
               double time) {
  CMOOSMsg m(MOOS_NOTIFY, var, value, time);
  m.SetSource(src);
  return m;
}
}  // namespace

BOOST_AUTO_TEST_CASE(table_layout) {
  MOOSMSG_LIST db;
  db.push_back(entry("RETURN", "false", "pHelmIvP", 1));
  db.push_back(entry("DEPLOY", "true", "uTimerScript", 1.92));
  CMOOSMsg d(MOOS_NOTIFY, "SPEED", 2.5, 22.581);
  d.SetSource("uPokeDB");
  db.push_back(d);
  BOOST_CHECK_EQUAL(pokeReport(kPriorHeading, {"DEPLOY", "RETURN", "SPEED", "NEW"}, db),
                    "PRIOR to Poking the MOOSDB\n"
                    "  VarName  (S)ource      (T)ime  VarValue\n"
                    "  -------  ------------  ------  --------\n"
                    "  DEPLOY   uTimerScript  1.92    \"true\"\n"
                    "  RETURN   pHelmIvP      1.00    \"false\"\n"
                    "  SPEED    uPokeDB       22.58   2.5\n"
                    "  NEW      n/a           n/a     n/a\n");
}

BOOST_AUTO_TEST_CASE(never_written_variable_is_na) {
  MOOSMSG_LIST db;
  CMOOSMsg m(MOOS_NOTIFY, "X", 0.0, -1);
  m.m_cDataType = MOOS_NOT_SET;
  db.push_back(m);
  BOOST_CHECK(pokeReport(kAfterHeading, {"X"}, db).find("  X        n/a       n/a     n/a\n") !=
              std::string::npos);
}
