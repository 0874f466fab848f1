#include <boost/test/unit_test.hpp>

#include "LogRecordFormatter.h"

namespace {

// A small LOGSTART keeps the time column exact (at 1.8e10 a double's step is ~4e-6 s).
constexpr double kStart = 1000.0;

CMOOSMsg mail(const std::string& key, double value, double since_start, const std::string& src,
              const std::string& aux = "") {
  CMOOSMsg m(MOOS_NOTIFY, key, value, kStart + since_start);
  m.SetSource(src);
  m.SetSourceAux(aux);
  return m;
}

CMOOSMsg mail(const std::string& key, const std::string& value, double since_start,
              const std::string& src, const std::string& aux = "") {
  CMOOSMsg m(MOOS_NOTIFY, key, value, kStart + since_start);
  m.SetSource(src);
  m.SetSourceAux(aux);
  return m;
}

LogRecordOptions options(bool aux) {
  LogRecordOptions o;
  o.log_start = kStart;
  o.log_aux_src = aux;
  return o;
}

}  // namespace

// Expected lines are copied from a log written by the original pLogger
// (fixtures/logs/alpha_warp10), trailing blank included.
BOOST_AUTO_TEST_CASE(doubles_and_strings_as_the_original_writes_them) {
  LogRecordFormatter f(options(true));
  std::string out;
  f.appendEntry(out, mail("NAV_Y", -20.0, 3.16074, "uSimMarineV22"));
  f.appendEntry(out, mail("DEPLOY", "false", 6.674, "pHelmIvP", "HELM_VAR_INIT"));
  f.appendEntry(out, mail("DB_EVENT", "connected=pLogger", 0.10509, "MOOSDB_alpha"));
  BOOST_TEST(out ==
             "3.16074         NAV_Y                uSimMarineV22   -20.00000    \n"
             "6.67400         DEPLOY               pHelmIvP:HELM_VAR_INIT false \n"
             "0.10509         DB_EVENT             MOOSDB_alpha    connected=pLogger \n");
}

BOOST_AUTO_TEST_CASE(aux_source_only_when_asked_for) {
  LogRecordFormatter f(options(false));
  std::string out;
  f.appendEntry(out, mail("DEPLOY", "false", 6.674, "pHelmIvP", "HELM_VAR_INIT"));
  BOOST_TEST(out == "6.67400         DEPLOY               pHelmIvP        false \n");
}

BOOST_AUTO_TEST_CASE(negative_times_precision_and_raw_strings) {
  LogRecordOptions o = options(false);
  o.double_precision = 2;
  LogRecordFormatter f(o);
  std::string out;
  f.appendEntry(out, mail("X", 3.14159, -0.0123, "a"));
  f.appendEntry(out, mail("S", "a, b=c\nsecond line", 1, "a"));
  BOOST_TEST(out ==
             "-0.01230        X                    a               3.14         \n"
             "1.00000         S                    a               a, b=c\nsecond line \n");
}

BOOST_AUTO_TEST_CASE(external_community_and_data_type_marks) {
  LogRecordOptions o = options(true);
  o.mark_externals = true;
  o.community = "shoreside";
  o.mark_data_type = true;
  LogRecordFormatter f(o);
  CMOOSMsg away = mail("NODE_REPORT", "NAME=abe", 2, "pShare", "x");
  away.m_sOriginatingCommunity = "abe";
  CMOOSMsg home = mail("SPEED", 1.5, 2, "uSim");
  home.m_sOriginatingCommunity = "shoreside";
  std::string out;
  f.appendEntry(out, away);
  f.appendEntry(out, home);
  BOOST_TEST(out ==
             "2.00000         NODE_REPORT          pShare:x@abe    S:NAME=abe \n"
             "2.00000         SPEED                uSim            D:1.50000      \n");
}

BOOST_AUTO_TEST_CASE(binary_payloads_go_to_the_blog_with_a_reference) {
  LogRecordFormatter f(options(false));
  const std::string payload("\x00\x01\xff\n\x02", 5);
  CMOOSMsg m(MOOS_NOTIFY, "IMAGE", payload.data(), payload.size(), kStart + 1.5);
  m.SetSource("iCamera");
  std::string alog, blog;
  uint64_t blog_size = 100;  // as if the .blog already held 100 bytes
  f.appendBinaryEntry(alog, blog, blog_size, "R.blog", m);
  const std::string prefix = "1.50000         IMAGE                iCamera         ";
  BOOST_TEST(blog == prefix + payload + "\n");
  BOOST_TEST(blog_size == 100 + blog.size());
  BOOST_TEST(alog == prefix + "<MOOS_BINARY>File=R.blog,Offset=" +
                         std::to_string(100 + prefix.size()) + ",Bytes=5</MOOS_BINARY>\n");
}
