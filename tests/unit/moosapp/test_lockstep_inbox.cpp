// A lock-step app's mail split at the DB's ticks: a tick's mail is what came before it.
#include <boost/test/unit_test.hpp>

#include "LockStepInbox.h"
#include "LockStepProtocol.h"

namespace {
CMOOSMsg mail(const std::string& key) { return CMOOSMsg(MOOS_NOTIFY, key, 1.0, 1.0); }
CMOOSMsg tick(double t) { return CMOOSMsg(MOOS_NOTIFY, lockstep::kTickVar, t, t); }
std::string keys(const MOOSMSG_LIST& l) {
  std::string out;
  for (const CMOOSMsg& m : l) out += (out.empty() ? "" : ",") + m.GetKey();
  return out;
}
}  // namespace

BOOST_AUTO_TEST_CASE(mail_waits_for_its_tick_and_later_mail_for_the_next) {
  LockStepInbox in;
  MOOSMSG_LIST fetched{mail("A"), mail("B")};
  in.add(fetched);
  BOOST_TEST(fetched.empty());
  MOOSMSG_LIST out;
  BOOST_TEST(!in.takeTick(out));  // no tick yet: nothing handed over
  BOOST_TEST(out.empty());
  MOOSMSG_LIST more{tick(10.25), mail("C"), tick(10.5)};
  in.add(more);
  auto t = in.takeTick(out);
  BOOST_REQUIRE(t);
  BOOST_TEST(*t == 10.25);
  BOOST_TEST(keys(out) == "A,B");
  out.clear();
  t = in.takeTick(out);
  BOOST_REQUIRE(t);
  BOOST_TEST(*t == 10.5);
  BOOST_TEST(keys(out) == "C");
  BOOST_TEST(in.empty());
}

BOOST_AUTO_TEST_CASE(a_tick_with_no_mail_before_it) {
  LockStepInbox in;
  MOOSMSG_LIST fetched{tick(3), mail("LATE")};
  in.add(fetched);
  MOOSMSG_LIST out;
  BOOST_TEST(*in.takeTick(out) == 3.0);
  BOOST_TEST(out.empty());
  BOOST_TEST(!in.takeTick(out));
  BOOST_TEST(!in.empty());
}
