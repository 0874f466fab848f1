#include <boost/test/unit_test.hpp>

#include "RealmReport.h"
#include "TextContains.h"
#include "realm_test_mail.h"

using moos::test::contains;

namespace {
struct Fixture {
  CommunityShadow shadow{"ben"};
  RealmReportOptions options;
  Fixture() {
    options.start_time = 1000;
    shadow.applyRWSummary(kProxSummary);
    shadow.onMail(realmMail("APPCAST_REQ",
                            "node=all,app=all,duration=3.0,key=uMAC_5533:app,thresh=run_warning",
                            "uMAC_5533", 1111.44, "shoreside"));
    shadow.onMail(realmMail("NAV_X", 5408.0, "uSimMarineX", 1111.69));
    shadow.onMail(realmMail("NODE_REPORT", "NAME=abe,X=5327,Y=-1769,SPD=0,HDG=287,TYPE=kayak",
                            "uFldNodeComms", 1039.22, "shoreside"));
    shadow.onMail(realmMail("APPCAST", "proc=pProxonoi!@#iter=3", "pProxonoi", 1026.28));
    shadow.onMail(realmMail("PROXONOI_PID", 63498.0, "pProxonoi", 999.58));
  }
  std::string text() const {
    std::string out;
    for (const std::string& l : realmReportLines(shadow, "pProxonoi", 33, options)) out += l + "\n";
    return out;
  }
};
}  // namespace

BOOST_FIXTURE_TEST_CASE(default_report_has_both_blocks_and_every_column, Fixture) {
  const std::string t = text();
  BOOST_TEST(t.rfind(std::string(67, '=') + "\npProxonoi", 0) == 0u, t);
  BOOST_TEST(contains(t, "ben (33)\n"), t);
  BOOST_TEST(contains(t,
                      "\nSubscriptions\n=============\n"
                      "Variable     Source         Time    Comm       Value\n"
                      "-----------  -------------  ------  ---------  -----\n"),
             t);
  BOOST_TEST(contains(t, "APPCAST_REQ  uMAC_5533      111.44  shoreside  node=all,app=all,"), t);
  BOOST_TEST(contains(t, "NAV_X        uSimMarineX    111.69  ben        5408\n"), t);
  BOOST_TEST(contains(t, "PROX_CLEAR   -              never   -          -\n"), t);
  BOOST_TEST(contains(t, "\nPublications\n============\n"), t);
  BOOST_TEST(contains(t, "APPCAST             pProxonoi  26.28  ben   formatted report\n"), t);
  BOOST_TEST(contains(t, "PROXONOI_PID        pProxonoi  -0.42  ben   63498\n"), t);
  BOOST_TEST(contains(t, "PPROXONOI_ITER_GAP  -          never  -     -\n"), t);
}

BOOST_FIXTURE_TEST_CASE(format_flags_drop_columns_rows_and_blocks, Fixture) {
  options.format.show_source = false;
  options.format.show_community = false;
  std::string t = text();
  BOOST_TEST(contains(t, "Variable     Time    Value\n"), t);
  BOOST_TEST(contains(t, "NAV_X        111.69  5408\n"), t);
  options.format.mask = true;
  t = text();
  BOOST_TEST(!contains(t, "PROX_CLEAR"), t);
  BOOST_TEST(contains(t, "NAV_X"), t);
  options.format.show_subscriptions = false;
  t = text();
  BOOST_TEST(!contains(t, "Subscriptions"), t);
  BOOST_TEST(contains(t, "Publications"), t);
  options.format.utc = true;
  BOOST_TEST(contains(text(), "PROXONOI_PID  999.58"), text());  // PPROXONOI_ITER_GAP masked
}

BOOST_FIXTURE_TEST_CASE(long_values_wrap_or_are_cut, Fixture) {
  options.format.show_source = false;
  options.format.show_community = false;
  options.wrap_length = 20;
  options.format.wrap = true;
  std::string t = text();
  BOOST_TEST(contains(t,
                      "NODE_REPORT  39.22   NAME=abe,X=5327,Y=-1\n"
                      "                     769,SPD=0,HDG=287,TY\n"
                      "                     PE=kayak\n"),
             t);
  options.format.wrap = false;
  options.format.trunc = true;
  options.trunc_length = 12;
  t = text();
  BOOST_TEST(contains(t, "NODE_REPORT  39.22   NAME=abe,X=5...\n"), t);
}
