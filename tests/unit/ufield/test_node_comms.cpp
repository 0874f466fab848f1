// uFldNodeComms' routing of node reports and node messages (users guide ch. 95).
#include <algorithm>
#include <boost/test/unit_test.hpp>

#include "MBUtils.h"
#include "NodeComms.h"
#include "PostingValues.h"
#include "XYCommsPulse.h"

namespace {
std::string report(const std::string& name, double x, double y, const std::string& group = "") {
  std::string r = "NAME=" + name + ",X=" + doubleToStringX(x, 2) + ",Y=" + doubleToStringX(y, 2) +
                  ",SPD=1,HDG=90,DEP=0,TYPE=kayak";
  if (!group.empty()) r += ",GROUP=" + group;
  return r;
}

NodeCommsConfig config() {
  NodeCommsConfig c;
  c.range = {100, 30};
  c.view_node_rpt_pulses = false;
  return c;
}
}  // namespace

BOOST_AUTO_TEST_CASE(reports_go_to_every_other_vehicle_in_comms_range) {
  NodeComms nc(config());
  nc.handleReport(report("alpha", 0, 0), 10);
  nc.handleReport(report("bravo", 80, 0), 10);
  nc.handleReport(report("charlie", 0, 150), 10);
  Postings posts = nc.iterate(10, 0);
  BOOST_TEST(varsOf(posts) == (std::vector<std::string>{"NODE_REPORT_BRAVO", "NODE_REPORT_ALPHA"}));
  BOOST_TEST(posts[0].sval.find("NAME=alpha") == 0u);
  BOOST_TEST(nc.iterate(11, 0).empty());  // nothing new
  nc.handleReport(report("bravo", 70, 0), 11);
  BOOST_TEST(varsOf(nc.iterate(11, 0)) == std::vector<std::string>{"NODE_REPORT_ALPHA"});
  BOOST_TEST(nc.reportsSent() == 3u);
}

BOOST_AUTO_TEST_CASE(groups_apply_outside_the_critical_range_only) {
  NodeCommsConfig c = config();
  c.groups = true;
  NodeComms nc(c);
  nc.handleReport(report("alpha", 0, 0, "red"), 1);
  nc.handleReport(report("bravo", 50, 0, "blue"), 1);
  nc.handleReport(report("charlie", 0, -60, "red"), 1);
  nc.handleReport(report("delta", 0, 20, "blue"), 1);  // within 30 m of alpha
  Postings posts = nc.iterate(1, 0);
  auto vars = varsOf(posts);
  // alpha -> charlie (same group) and delta (critical); bravo -> delta; charlie -> alpha;
  // delta -> alpha (critical) and bravo.
  std::sort(vars.begin(), vars.end());
  BOOST_TEST(vars == (std::vector<std::string>{"NODE_REPORT_ALPHA", "NODE_REPORT_ALPHA",
                                               "NODE_REPORT_BRAVO", "NODE_REPORT_CHARLIE",
                                               "NODE_REPORT_DELTA", "NODE_REPORT_DELTA"}));
}

BOOST_AUTO_TEST_CASE(stale_vehicles_receive_nothing_and_are_forgotten_later) {
  NodeComms nc(config());
  nc.handleReport(report("alpha", 0, 0), 0);
  nc.handleReport(report("bravo", 10, 0), 0);
  nc.iterate(0, 0);
  nc.handleReport(report("alpha", 1, 0), 6);  // bravo's last report is 6 s old
  BOOST_TEST(nc.iterate(6, 0).empty());
  BOOST_TEST(nc.staleVehicles(6) == 1u);
  nc.handleReport(report("alpha", 2, 0), 101);
  nc.iterate(101, 0);
  BOOST_TEST(nc.vehicles().size() == 1u);  // bravo silent for over 100 s
}

BOOST_AUTO_TEST_CASE(stealth_and_earange_from_mail_change_who_hears_whom) {
  NodeComms nc(config());
  BOOST_TEST(nc.handleStealth("vname=alpha, stealth=0.5"));
  nc.handleReport(report("alpha", 0, 0), 1);
  nc.handleReport(report("bravo", 60, 0), 1);
  BOOST_TEST(varsOf(nc.iterate(1, 0)) == std::vector<std::string>{"NODE_REPORT_ALPHA"});
  BOOST_TEST(nc.handleEarange("vname=bravo, earange=2"));  // cancels alpha's stealth
  nc.handleReport(report("alpha", 0, 0), 2);
  BOOST_TEST(varsOf(nc.iterate(2, 0)) == std::vector<std::string>{"NODE_REPORT_BRAVO"});
  BOOST_TEST(!nc.handleStealth("alpha 0.5"));
}

BOOST_AUTO_TEST_CASE(min_rpt_interval_spaces_reports_per_pair) {
  NodeCommsConfig c = config();
  c.min_rpt_interval = 5;
  NodeComms nc(c);
  unsigned to_bravo = 0;
  for (int t = 0; t <= 10; ++t) {
    nc.handleReport(report("alpha", 0, 0), t);
    nc.handleReport(report("bravo", 10, 0), t);
    to_bravo += countOf(nc.iterate(t, 0), "NODE_REPORT_BRAVO");
  }
  BOOST_TEST(to_bravo == 3u);  // at 0, 5 and 10
}

BOOST_AUTO_TEST_CASE(a_full_report_request_overrides_range_once) {
  NodeComms nc(config());
  nc.handleReport(report("alpha", 0, 0), 1);
  nc.handleReport(report("bravo", 500, 0), 1);
  nc.iterate(1, 0);
  nc.handleFullReportRequest("bravo");
  nc.handleReport(report("alpha", 0, 0), 2);
  nc.handleReport(report("bravo", 500, 0), 2);
  BOOST_TEST(varsOf(nc.iterate(2, 0)) == std::vector<std::string>{"NODE_REPORT_BRAVO"});
  nc.handleReport(report("alpha", 0, 0), 3);
  BOOST_TEST(nc.iterate(3, 0).empty());
}

BOOST_AUTO_TEST_CASE(an_ignored_group_is_not_heard_at_all) {
  NodeCommsConfig c = config();
  c.ignore_group = "spectators";
  NodeComms nc(c);
  BOOST_TEST(!nc.handleReport(report("alpha", 0, 0, "spectators"), 1));
  BOOST_TEST(nc.handleReport(report("bravo", 0, 0, "red"), 1));
  BOOST_TEST(nc.vehicles().size() == 1u);
}

// m2_berta: pNodeReporter sends only LAT/LON (coord_policy_global); the shoreside forwards
// the report with X/Y filled in from its own datum.
BOOST_AUTO_TEST_CASE(earth_only_reports_are_forwarded_with_local_coordinates) {
  NodeCommsConfig c = config();
  c.range.comms_range = 500;
  NodeComms nc(c);
  CMOOSGeodesy geo;
  BOOST_REQUIRE(geo.Initialise(43.8253, -70.3304));
  nc.setGeodesy(geo);
  double lat = 0, lon = 0;
  BOOST_REQUIRE(geo.UTM2LatLong(180, 0, lat, lon));
  nc.handleReport("NAME=ben,SPD=0,HDG=180,DEP=0,LAT=" + doubleToString(lat, 8) +
                      ",LON=" + doubleToString(lon, 8) + ",TYPE=kayak,COLOR=red,MODE=PARK",
                  1);
  nc.handleReport("NAME=abe,SPD=0,HDG=180,DEP=0,LAT=43.8253,LON=-70.3304,TYPE=kayak", 1);
  Postings posts = nc.iterate(1, 0);
  BOOST_REQUIRE_EQUAL(posts.size(), 2u);
  const Posting& to_abe = posts[0].var == "NODE_REPORT_ABE" ? posts[0] : posts[1];
  BOOST_TEST(to_abe.sval.find("NAME=ben,X=180,Y=0,SPD=0,HDG=180,DEP=0,LAT=") == 0u, to_abe.sval);
}

BOOST_AUTO_TEST_CASE(report_pulses_are_drawn_from_sender_to_receiver) {
  NodeCommsConfig c = config();
  c.view_node_rpt_pulses = true;
  NodeComms nc(c);
  nc.handleReport(report("james", 109.63, -60.06) + ",COLOR=red", 5);
  nc.handleReport(report("ike", 30.96, -60.22), 5);
  Postings posts = nc.iterate(5, 0);
  std::optional<XYCommsPulse> pulse;
  for (const Posting& p : posts)
    if (p.var == "VIEW_COMMS_PULSE" && p.sval.find("label=JAMES2IKE") != std::string::npos)
      pulse = stringToCommsPulse(p.sval);
  BOOST_REQUIRE(pulse);
  BOOST_TEST(pulse->get_sx() == 109.63);
  BOOST_TEST(pulse->get_tx() == 30.96);
  BOOST_TEST(pulse->get_fill_color() == "red");
  BOOST_TEST(pulse->get_duration() == 10.0);
  nc.setViewReportPulses(false);
  nc.handleReport(report("james", 100, -60), 6);
  BOOST_TEST(countOf(nc.iterate(6, 0), "VIEW_COMMS_PULSE") == 0u);
}

BOOST_AUTO_TEST_CASE(messages_are_routed_by_address_and_range_with_a_white_pulse) {
  NodeComms nc(config());
  nc.handleReport(report("alpha", 0, 0), 1);
  nc.handleReport(report("bravo", 50, 0), 1);
  nc.handleReport(report("charlie", 0, 500), 1);
  nc.iterate(1, 0);
  const std::string msg = "src_node=alpha,dest_node=bravo,var_name=FOOBAR,string_val=hello";
  nc.handleMessage(msg);
  Postings posts = nc.iterate(2, 0);
  BOOST_TEST(varsOf(posts) == (std::vector<std::string>{"NODE_MESSAGE_BRAVO", "VIEW_COMMS_PULSE"}));
  BOOST_TEST(posts[0].sval == msg);
  BOOST_TEST(posts[1].sval.find("label=ALPHA2BRAVO_MSG") != std::string::npos);
  BOOST_TEST(posts[1].sval.find("fill_color=white") != std::string::npos);
  BOOST_TEST(nc.takeEvents() == std::vector<std::string>{"Msg rec'd: " + msg});

  nc.handleMessage("src_node=alpha,dest_node=charlie,var_name=X,string_val=1");
  BOOST_TEST(nc.iterate(40, 0).empty());  // charlie is 500 m away (and stale by now)
  BOOST_TEST(nc.messageStats().stale_receiver == 1u);
}

// 95.4.2: with a 60 s interval, an attempt 58 s after a send is ignored as if it never
// happened; one at 62 s goes through; a later attempt that fails still restarts the clock.
BOOST_AUTO_TEST_CASE(min_msg_interval_counts_from_the_last_attempt_past_it) {
  NodeCommsConfig c = config();
  c.min_msg_interval = 60;
  c.stale_time = 1000;
  c.stale_forget = 1000;
  NodeComms nc(c);
  nc.handleReport(report("alpha", 0, 0), 0);
  nc.handleReport(report("bravo", 10, 0), 0);
  const std::string msg = "src_node=alpha,dest_node=bravo,var_name=X,string_val=1";
  auto sendAt = [&](double t, const std::string& m) {
    nc.handleMessage(m);
    return countOf(nc.iterate(t, 0), "NODE_MESSAGE_BRAVO");
  };
  BOOST_TEST(sendAt(0, msg) == 1u);
  BOOST_TEST(sendAt(58, msg) == 0u);
  BOOST_TEST(nc.messageStats().too_recent == 1u);
  BOOST_TEST(sendAt(62, msg) == 1u);
  // At 124 the message fails (too long) ...
  const std::string long_msg =
      "src_node=alpha,dest_node=bravo,var_name=X,string_val=" + std::string(1001, 'x');
  BOOST_TEST(sendAt(124, long_msg) == 0u);
  BOOST_TEST(nc.messageStats().too_long == 1u);
  // ... so 60 more seconds are needed: 150 is too soon, 185 is fine.
  BOOST_TEST(sendAt(150, msg) == 0u);
  BOOST_TEST(sendAt(185, msg) == 1u);
}

BOOST_AUTO_TEST_CASE(group_and_list_destinations_get_one_copy_each) {
  NodeCommsConfig c = config();
  c.min_msg_interval = 0;
  NodeComms nc(c);
  nc.handleReport(report("alpha", 0, 0, "red"), 1);
  nc.handleReport(report("bravo", 10, 0, "red"), 1);
  nc.handleReport(report("charlie", 20, 0, "blue"), 1);
  nc.handleReport(report("gilda", 30, 0, "red"), 1);
  nc.iterate(1, 0);
  nc.handleMessage(
      "src_node=alpha,dest_node=bravo:charlie,dest_group=red,var_name=FOOBAR,string_val=hi");
  Postings posts = nc.iterate(2, 0);
  BOOST_TEST(countOf(posts, "NODE_MESSAGE_BRAVO") == 1u);
  BOOST_TEST(countOf(posts, "NODE_MESSAGE_CHARLIE") == 1u);
  BOOST_TEST(countOf(posts, "NODE_MESSAGE_GILDA") == 1u);
  BOOST_TEST(countOf(posts, "NODE_MESSAGE_ALPHA") == 0u);
  nc.handleMessage("src_node=alpha,dest_node=all,var_name=FOOBAR,string_val=hi");
  BOOST_TEST(countOf(nc.iterate(3, 0), "VIEW_COMMS_PULSE") == 3u);
}

BOOST_AUTO_TEST_CASE(blocked_messages_are_counted_by_reason) {
  NodeCommsConfig c = config();
  c.min_msg_interval = 0;
  c.msg_groups = true;
  NodeComms nc(c);
  nc.handleReport(report("alpha", 0, 0, "red"), 1);
  nc.handleReport(report("bravo", 150, 0, "red"), 1);
  nc.handleReport(report("charlie", 10, 0, "blue"), 1);
  nc.iterate(1, 0);
  nc.handleMessage("var_name=X,string_val=1");                                   // invalid
  nc.handleMessage("src_node=zulu,dest_node=bravo,var_name=X,string_val=1");     // no report
  nc.handleMessage("src_node=alpha,dest_node=nobody,var_name=X,string_val=1");   // unknown
  nc.handleMessage("src_node=alpha,dest_node=bravo,var_name=X,string_val=1");    // far
  nc.handleMessage("src_node=alpha,dest_node=charlie,var_name=X,string_val=1");  // group
  BOOST_TEST(nc.iterate(2, 0).empty());
  const NodeComms::MessageStats& s = nc.messageStats();
  BOOST_TEST(s.received == 5u);
  BOOST_TEST(s.invalid == 1u);
  BOOST_TEST(s.missing_info == 2u);
  BOOST_TEST(s.range_too_far == 1u);
  BOOST_TEST(s.group_mismatch == 1u);
  BOOST_TEST(s.blocked() == 5u);
}

BOOST_AUTO_TEST_CASE(shared_reports_are_reposted_at_a_real_time_rate) {
  NodeComms nc(config());
  BOOST_TEST(nc.setSharedReports("true"));
  unsigned unc = 0;
  // 100 reports over 1 real second (time warp 50: 50 MOOS seconds).
  for (int i = 0; i < 100; ++i) {
    nc.handleReport(report("alpha", i, 0), i * 0.5);
    unc += countOf(nc.iterate(i * 0.5, 1000 + i * 0.01), "NODE_REPORT_UNC");
  }
  BOOST_TEST(unc >= 10u);
  BOOST_TEST(unc <= 11u);
  BOOST_TEST(!nc.setSharedReports("sometimes"));
}
