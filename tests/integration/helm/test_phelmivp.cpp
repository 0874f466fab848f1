#include <boost/test/unit_test.hpp>

#include "HelmRun.h"
#include "IvPFunctionCodec.h"
#include "IvPFunctionPackets.h"

using namespace helmtest;

BOOST_AUTO_TEST_CASE(parks_then_drives_on_manual_override) {
  HelmRun run;
  BOOST_CHECK(run.helm->output().find("InitializeBehavior: found dynamic behavior "
                                      "BHV_ConstantSpeed") != std::string::npos);
  BOOST_CHECK(run.waitFor("IVPHELM_STATE", "PARK"));
  BOOST_CHECK(run.waitFor("DEPLOY", "false"));  // the helm's initialize

  run.mark();
  run.client->notify("MOOS_MANUAL_OVERRIDE", "false");
  BOOST_CHECK(run.waitFor("IVPHELM_STATE", "DRIVE"));
  BOOST_CHECK(run.waitFor("IVPHELM_ALLSTOP", "NothingToDo"));
  BOOST_CHECK(run.waitFor("MODE", "INACTIVE"));

  run.mark();
  run.client->notify("DEPLOY", "true");
  BOOST_CHECK(run.waitFor("DESIRED_SPEED", 1.2));
  BOOST_CHECK(run.waitFor("DESIRED_HEADING", 135.0));
  BOOST_CHECK(run.waitFor("IVPHELM_ALLSTOP", "clear"));

  run.mark();
  run.client->notify("MOOS_MANUAL_OVERRIDE", "true");
  BOOST_CHECK(run.waitFor("IVPHELM_ALLSTOP", "ManualOverride"));
  BOOST_CHECK(run.waitFor("IVPHELM_STATE", "PARK"));
}

BOOST_AUTO_TEST_CASE(start_in_drive_and_malconfig) {
  {
    HelmRun run("  start_in_drive = true\n");
    BOOST_CHECK(run.waitFor("IVPHELM_STATE", "DRIVE"));
  }
  {
    HelmRun run("", "Behavior = BHV_ConstantSpeed\n{\n  name = s\n  pwt = -1\n}\n");
    BOOST_CHECK(run.waitFor("IVPHELM_STATE", "MALCONFIG"));
    BOOST_CHECK(run.helm->output().find("MALCONFIG: ") != std::string::npos);
    run.mark();
    run.client->notify("MOOS_MANUAL_OVERRIDE", "false");
    BOOST_CHECK(run.waitFor("IVPHELM_STATE", "MALCONFIG"));
    BOOST_CHECK(run.helm->running());
  }
}

// Guide §5.7, the Kilo crash case: a standby helm takes over (DRIVE+) once the primary's
// heartbeat stops.
BOOST_AUTO_TEST_CASE(standby_helm_takes_over_from_a_crashed_primary) {
  HelmRun run("  start_in_drive = true\n", kBhv,
              "ProcessConfig = pHelmIvP_Standby\n{\n  AppTick = 10\n  CommsTick = 10\n"
              "  domain = course:0:359:360\n  domain = speed:0:4:21\n  standby = 1\n}\n");
  TestProcess standby("pHelmIvP", {run.moos_path, run.bhv_path, "--alias=pHelmIvP_Standby"});
  BOOST_REQUIRE(standby.waitForOutput("pHelmIvP is Running", 10));
  BOOST_CHECK(run.waitFor("IVPHELM_STATE", "STANDBY"));
  BOOST_CHECK(run.waitFor("IVPHELM_STATE", "DRIVE"));
  run.client->notify("DEPLOY", "true");
  BOOST_CHECK(run.waitFor("DESIRED_SPEED", 1.2));
  run.helm->stop(9);  // the primary crashes
  run.mark();
  BOOST_CHECK(run.waitFor("IVPHELM_STATE", "DRIVE+", 10));
  run.mark();
  BOOST_CHECK(run.waitFor("DESIRED_SPEED", 1.2));
  BOOST_CHECK(standby.running());
}

// What the original's tools read: source-aux on the helm's posts, BHV_IPF in the original's
// packets after the iteration's IVPHELM_ITER, and the appcast's helm report.
BOOST_AUTO_TEST_CASE(posts_reach_the_db_in_the_originals_form) {
  HelmRun run("  start_in_drive = true\n");
  for (const char* var : {"BHV_IPF", "IVPHELM_ITER", "IVPHELM_SUMMARY", "APPCAST"})
    run.client->registerVar(var);
  BOOST_CHECK(run.waitFor([](const CMOOSMsg& m) {
    return m.GetKey() == "DEPLOY" && m.GetSourceAux() == "HELM_VAR_INIT";
  }));
  run.client->notify("DEPLOY", "true");
  BOOST_CHECK(run.waitFor([](const CMOOSMsg& m) {
    return m.GetKey() == "MODE" && m.GetString() == "ACTIVE" && m.GetSourceAux() == "HELM_MODE";
  }));
  // A function from "spd": its packet, with source-aux "spd", after its iteration's ITER.
  BOOST_REQUIRE(run.waitFor(
      [](const CMOOSMsg& m) { return m.GetKey() == "BHV_IPF" && m.GetSourceAux() == "spd"; }));
  std::string packet;
  double last_iter = -1, iter_of_packet = -2;
  for (const CMOOSMsg& m : run.m_seen) {
    if (m.GetKey() == "IVPHELM_ITER") last_iter = m.GetDouble();
    if (m.GetKey() == "BHV_IPF" && m.GetSourceAux() == "spd") {
      packet = m.GetString();
      iter_of_packet = last_iter;
      break;
    }
  }
  IvPFunctionPacketJoiner joiner;
  std::string id, encoded, err;
  BOOST_REQUIRE_MESSAGE(joiner.add(packet, id, encoded, err), packet + ": " + err);
  BOOST_CHECK_EQUAL(id, "spd^" + std::to_string(static_cast<int>(iter_of_packet)));
  std::unique_ptr<IvPFunction> ipf(StringToIvPFunction(encoded, err));
  BOOST_REQUIRE_MESSAGE(ipf, err);
  BOOST_CHECK_EQUAL(ipf->getVarName(0), "speed");
  BOOST_CHECK(run.waitFor([](const CMOOSMsg& m) {
    return m.GetKey() == "IVPHELM_SUMMARY" && m.GetSourceAux().empty() &&
           m.GetString().find("active_bhvs=spd$") != std::string::npos;
  }));

  run.client->notify("APPCAST_REQ", "node=all,app=pHelmIvP,duration=10,key=test,thresh=any");
  BOOST_CHECK(run.waitFor([](const CMOOSMsg& m) {
    const std::string& v = m.GetString();
    return m.GetKey() == "APPCAST" &&
           v.find("Helm Decision: [course,0,359,360] [speed,0,4,21]") != std::string::npos &&
           v.find("Behaviors Active: ---------- (2)") != std::string::npos &&
           v.find("  speed = 1.2") != std::string::npos;
  }));
}
