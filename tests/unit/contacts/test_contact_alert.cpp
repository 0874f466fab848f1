// Alert lines of the mission file and BCM_ALERT_REQUEST mail (guide 49.2), in the forms the
// guide and the original's missions and helm write them.
#include <boost/test/unit_test.hpp>

#include "ContactAlert.h"

namespace {

ContactAlert apply(const std::vector<std::string>& lines) {
  ContactAlert a;
  for (const auto& line : lines) {
    std::string error;
    auto parsed = parseAlertLine(line, error);
    BOOST_REQUIRE_MESSAGE(parsed, error);
    BOOST_REQUIRE_MESSAGE(applyAlertLine(a, *parsed, error), error);
  }
  return a;
}

}  // namespace

BOOST_AUTO_TEST_CASE(one_line_or_several_give_the_same_alert) {
  const ContactAlert one =
      apply({"id=K8, on_flag=SAY_MOOS=alarm, off_flag=SAY_MOOS=ok, alert_range=20, cpa_range=30"});
  const ContactAlert four = apply({"id=K8, on_flag=SAY_MOOS=alarm", "id=K8, off_flag=SAY_MOOS=ok",
                                   "id=K8, alert_range=20", "id=K8, cpa_range=30"});
  for (const ContactAlert* a : {&one, &four}) {
    BOOST_CHECK_EQUAL(a->id, "K8");
    BOOST_CHECK_EQUAL(a->alert_range, 20);
    BOOST_CHECK_EQUAL(a->cpa_range, 30);
    BOOST_REQUIRE_EQUAL(a->on_flags.size(), 1u);
    BOOST_CHECK_EQUAL(a->on_flags[0].text(), "SAY_MOOS=alarm");
    BOOST_REQUIRE_EQUAL(a->off_flags.size(), 1u);
    BOOST_CHECK(a->valid());
  }
}

BOOST_AUTO_TEST_CASE(the_helm_request_of_the_berta_mission) {
  // As the original's helm posts it (m2_berta_nowhitelist, abe's log).
  const ContactAlert a =
      apply({"id=avdcol_, on_flag=CONTACT_INFO=name=$[VNAME] # contact=$[VNAME],alert_range=80, "
             "cpa_range=85"});
  BOOST_REQUIRE_EQUAL(a.on_flags.size(), 1u);
  BOOST_CHECK_EQUAL(a.on_flags[0].var, "CONTACT_INFO");
  BOOST_CHECK_EQUAL(a.on_flags[0].value, "name=$[VNAME] # contact=$[VNAME]");
  BOOST_CHECK_EQUAL(a.alert_range, 80);
  BOOST_CHECK_EQUAL(a.effectiveCpaRange(), 85);
  ContactRecord ben;
  ben.name = "ben";
  BOOST_CHECK_EQUAL(expandAlertMacros(a.on_flags[0].value, ben), "name=ben # contact=ben");
}

BOOST_AUTO_TEST_CASE(older_forms_var_val_range_and_cpa_names) {
  const ContactAlert a =
      apply({"id=avd, var=CONTACT_INFO, val=\"name=avd_${VNAME} # contact=${VNAME}\"",
             "id=avd, range=40, alert_range_cpa=25", "id=avd, onflag=SAY=$[VTYPE]"});
  BOOST_REQUIRE_EQUAL(a.on_flags.size(), 2u);
  BOOST_CHECK_EQUAL(a.on_flags[0].value, "name=avd_${VNAME} # contact=${VNAME}");
  BOOST_CHECK_EQUAL(a.alert_range, 40);
  // A CPA range below the alert range is raised to it.
  BOOST_CHECK_EQUAL(a.effectiveCpaRange(), 40);
  ContactRecord c;
  c.name = "gus";
  c.type = "kayak";
  BOOST_CHECK_EQUAL(expandAlertMacros(a.on_flags[0].value, c), "name=avd_gus # contact=gus");
  BOOST_CHECK_EQUAL(expandAlertMacros(a.on_flags[1].value, c), "kayak");
}

BOOST_AUTO_TEST_CASE(filters_in_an_alert_and_repeated_requests) {
  ContactAlert a =
      apply({"id=k8, onflag=SAY_MOOS=alert, alert_range=20, cpa_range=40, "
             "match_region=pts={10,-40:-50,-80:-30,-140:50,-100}, match_group=blue"});
  ContactRecord c;
  c.name = "x";
  c.group = "blue";
  c.x = 0;
  c.y = -80;
  BOOST_CHECK(a.filter.passes(c));
  c.group = "red";
  BOOST_CHECK(!a.filter.passes(c));
  // The same request again adds no second posting.
  std::string error;
  auto again = parseAlertLine("id=k8, onflag=SAY_MOOS=alert", error);
  BOOST_REQUIRE(applyAlertLine(a, *again, error));
  BOOST_CHECK_EQUAL(a.on_flags.size(), 1u);
}

BOOST_AUTO_TEST_CASE(bad_lines_are_refused) {
  std::string error;
  BOOST_CHECK(!parseAlertLine("on_flag=X=1, alert_range=5", error));
  BOOST_CHECK(error.find("without an id") != std::string::npos);
  ContactAlert a;
  auto line = parseAlertLine("id=a, alert_range=-3", error);
  BOOST_REQUIRE(line);
  BOOST_CHECK(!applyAlertLine(a, *line, error));
  BOOST_CHECK(error.find("alert_range=-3") != std::string::npos);
  line = parseAlertLine("id=a, bogus=1", error);
  BOOST_CHECK(!applyAlertLine(a, *line, error));
  line = parseAlertLine("id=a, var=X", error);
  BOOST_CHECK(!applyAlertLine(a, *line, error));
  // Without a posting an alert is not valid.
  line = parseAlertLine("id=b, alert_range=10", error);
  ContactAlert b;
  BOOST_REQUIRE(applyAlertLine(b, *line, error));
  BOOST_CHECK(!b.valid());
}
