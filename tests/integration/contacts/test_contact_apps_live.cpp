// The contact side's apps with a real MOOSDB: a contact manager (under both its names) takes
// the helm's alert request and alerts it, by its flag, once a contact closes within the
// alert range; uFldCollisionDetect rates two vehicles' pass from their node reports.
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "MBUtils.h"
#include "MOOSDBProcess.h"
#include "TempFile.h"
#include "TestProcess.h"
#include "WireTestClient.h"

using moos::test::MOOSDBProcess;
using moos::test::TempFile;
using moos::test::TestProcess;
using moos::test::WireTestClient;

namespace {

std::string mission(int port, const std::string& community, const std::string& program,
                    const std::string& block) {
  return "ServerHost = 127.0.0.1\nServerPort = " + std::to_string(port) +
         "\nCommunity = " + community + "\nTERM_REPORTING = false\n\nProcessConfig = " + program +
         "\n{\n  AppTick = 10\n  CommsTick = 10\n" + block + "}\n";
}

auto keyIs(const std::string& key) {
  return [key](const CMOOSMsg& m) { return m.GetKey() == key; };
}

std::vector<std::string> valuesOf(const std::vector<CMOOSMsg>& mail, const std::string& key) {
  std::vector<std::string> out;
  for (const CMOOSMsg& m : mail)
    if (m.GetKey() == key) out.push_back(m.GetString());
  return out;
}

std::string report(const std::string& name, double x, double y, double hdg, double spd) {
  return "NAME=" + name + ",X=" + doubleToStringX(x, 2) + ",Y=" + doubleToStringX(y, 2) +
         ",SPD=" + doubleToStringX(spd, 2) + ",HDG=" + doubleToStringX(hdg, 2) +
         ",TYPE=kayak,GROUP=blue";
}

}  // namespace

BOOST_AUTO_TEST_CASE(a_contact_manager_alerts_the_helm_of_a_closing_contact) {
  for (const std::string program : {"pContactMgrV20", "pBasicContactMgr"}) {
    BOOST_TEST_CONTEXT(program) {
      MOOSDBProcess db({}, "Community = abe\n");
      TempFile moos{moos::test::writeTempFile(
          mission(db.port(), "abe", program, "  alert_verbose = true\n"), ".moos")};
      WireTestClient watch(db.port());
      watch.handshake("uWatch");
      for (const char* v : {"CONTACT_INFO", "CONTACTS_LIST", "CONTACTS_ALERTED", "ALERT_VERBOSE"})
        watch.registerVar(v);
      TestProcess mgr(program, {moos.path});

      // Ownship at the origin heading north; the helm's template asks for alerts.
      WireTestClient helm(db.port());
      helm.handshake("pHelmIvP");
      helm.notify("NAV_X", 0.0);
      helm.notify("NAV_Y", 0.0);
      helm.notify("NAV_HEADING", 0.0);
      helm.notify("NAV_SPEED", 2.0);
      helm.notify("IVPHELM_STATE", std::string("DRIVE"));
      helm.notify("BCM_ALERT_REQUEST",
                  std::string("id=avdcol_, on_flag=CONTACT_INFO=name=$[VNAME] # "
                              "contact=$[VNAME],alert_range=80, cpa_range=85"));
      WireTestClient share(db.port());
      share.handshake("pShare");
      // 200 m north heading south: a contact, not yet alerted.
      share.notify("NODE_REPORT", report("ben", 0, 200, 180, 2));
      auto known = watch.collect(keyIs("CONTACTS_LIST"), 15);
      BOOST_REQUIRE_MESSAGE(!valuesOf(known, "CONTACTS_LIST").empty(), mgr.errorOutput());
      BOOST_TEST(valuesOf(known, "CONTACTS_LIST").back() == "ben");
      BOOST_TEST(valuesOf(known, "CONTACT_INFO").empty());
      // 60 m: within the alert range, the helm is told to spawn for ben.
      share.notify("NODE_REPORT", report("ben", 0, 60, 180, 2));
      bool informed = false, listed = false;
      watch.collect(
          [&](const CMOOSMsg& m) {
            informed = informed ||
                       (m.GetKey() == "CONTACT_INFO" && m.GetString() == "name=ben # contact=ben");
            listed =
                listed || (m.GetKey() == "CONTACTS_ALERTED" && m.GetString() == "(ben,avdcol_)");
            return informed && listed;
          },
          15);
      BOOST_TEST(informed, mgr.errorOutput());
      BOOST_TEST(listed);
    }
  }
}

BOOST_AUTO_TEST_CASE(the_collision_detector_rates_a_pass_at_five_metres_a_near_miss) {
  MOOSDBProcess db({}, "Community = shoreside\n");
  TempFile moos{moos::test::writeTempFile(
      mission(db.port(), "shoreside", "uFldCollisionDetect",
              "  encounter_range = 20\n  near_miss_range = 6\n  collision_range = 3\n"
              "  post_closest_range = true\n  report_all_encounters = true\n"
              "  near_miss_flag = NEAR_MISS_$UP_V1 = $CPA\n"),
      ".moos")};
  WireTestClient watch(db.port());
  watch.handshake("uWatch");
  for (const char* v : {"UCD_CLOSEST_RANGE", "UCD_REPORT", "NEAR_MISS_TOTAL", "COLLISION_TOTAL",
                        "ENCOUNTER_TOTAL", "NEAR_MISS_ABE", "COLLISION_DETECT_PARAMS"})
    watch.registerVar(v);
  TestProcess det("uFldCollisionDetect", {moos.path});
  // Its parameters go out at its first iteration, once it has registered for NODE_REPORT.
  BOOST_REQUIRE_MESSAGE(!watch.collect(keyIs("COLLISION_DETECT_PARAMS"), 15).empty(),
                        det.errorOutput());
  WireTestClient share(db.port());
  share.handshake("pShare");
  // What the detector rates may come while the test waits for a range.
  double near_misses = -1, collisions = -1;
  std::string ucd, flag;
  const auto note = [&](const CMOOSMsg& m) {
    if (m.GetKey() == "NEAR_MISS_TOTAL") near_misses = m.GetDouble();
    if (m.GetKey() == "COLLISION_TOTAL") collisions = m.GetDouble();
    if (m.GetKey() == "UCD_REPORT") ucd = m.GetString();
    if (m.GetKey() == "NEAR_MISS_ABE")
      flag = m.IsDouble() ? doubleToStringX(m.GetDouble(), 2) : m.GetString();
  };
  // abe holds at the origin; ben passes 5 m north of it, west-bound, a report at a time,
  // each seen by the detector (its closest range) before the next.
  for (double x : {40.0, 20.0, -25.0, -45.0}) {
    share.notify("NODE_REPORT", report("abe", 0, 0, 0, 0));
    share.notify("NODE_REPORT", report("ben", x, 5, 270, 0));
    const double range = std::hypot(x, 5);
    bool seen = false;
    watch.collect(
        [&](const CMOOSMsg& m) {
          note(m);
          seen = m.GetKey() == "UCD_CLOSEST_RANGE" && std::fabs(m.GetDouble() - range) < 0.01;
          return seen;
        },
        15);
    BOOST_REQUIRE_MESSAGE(seen, "range " << range << " never seen: " << det.errorOutput());
  }
  watch.collect(
      [&](const CMOOSMsg& m) {
        note(m);
        return near_misses == 1 && !ucd.empty() && !flag.empty();
      },
      5);
  BOOST_TEST(near_misses == 1);
  BOOST_TEST(collisions != 1);
  BOOST_TEST(ucd == "cpa=5,vname1=abe,vname2=ben,rank=near_miss");
  BOOST_TEST(flag == "5");
}
