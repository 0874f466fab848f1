#include <boost/test/unit_test.hpp>

#include "HelmTestSupport.h"
#include "IvPFunctionCodec.h"
#include "IvPFunctionPackets.h"

namespace {

const char* kOne =
    "initialize DEPLOY = false\n"
    "Behavior = BHV_TestSpeed\n{\n"
    "  name = go\n"
    "  condition = DEPLOY = true\n"
    "  speed = 2\n"
    "  runflag = RUNNING = yes\n"
    "  idleflag = RUNNING = no\n"
    "  activeflag = ACTIVE = 1\n"
    "  inactiveflag = ACTIVE = 0\n"
    "}\n";

}  // namespace

BOOST_AUTO_TEST_CASE(starts_parked_and_drives_on_manual_override_false) {
  HelmFixture f(kOne);
  BOOST_CHECK(f.helm->getConfigProblems().empty());
  auto r = f.step();
  BOOST_CHECK(r.state == HelmState::Park);
  BOOST_CHECK(posted(r, "IVPHELM_STATE", "PARK"));
  BOOST_CHECK(posted(r, "DEPLOY", "false"));  // initialize reaches the DB after iteration 1
  BOOST_CHECK(posted(r, "IVPHELM_DOMAIN", "speed,0,3,16"));
  // Parked from the start, as the original: the reason and one zero per variable.
  BOOST_CHECK(posted(r, "IVPHELM_ALLSTOP", "ManualOverride"));
  BOOST_CHECK((postsOf(r, "DESIRED_SPEED") == std::vector<std::string>{"0"}));
  BOOST_CHECK_EQUAL(r.iteration, 0u);
  BOOST_CHECK(postsOf(f.step(), "DESIRED_SPEED").empty());

  f.mail("MOOS_MANUAL_OVERRIDE", "FALSE");
  r = f.step();
  BOOST_CHECK(posted(r, "IVPHELM_STATE", "DRIVE"));
  BOOST_CHECK_EQUAL(r.iteration, 1u);
  // Idle: nothing to do, all-stop values and the idle flag.
  BOOST_CHECK(posted(r, "IVPHELM_ALLSTOP", "NothingToDo"));
  BOOST_CHECK(posted(r, "DESIRED_SPEED", "0"));
  BOOST_CHECK(posted(r, "RUNNING", "no"));
  BOOST_CHECK(postsOf(r, "ACTIVE").empty());
  BOOST_CHECK(posted(r, "IVPHELM_LIFE_EVENT",
                     "iter=0,time=3.00, bname=go, btype=BHV_TestSpeed, event=spawn, "
                     "seed=helm_startup,iter=1"));

  f.mail("DEPLOY", "true");
  r = f.step();
  BOOST_CHECK(r.decided);
  BOOST_CHECK(posted(r, "DESIRED_SPEED", "2"));
  BOOST_CHECK(posted(r, "IVPHELM_ALLSTOP", "clear"));
  BOOST_CHECK(posted(r, "RUNNING", "yes"));
  BOOST_CHECK(posted(r, "ACTIVE", "1"));
  BOOST_CHECK_EQUAL(postsOf(r, "BHV_IPF").size(), 1u);
  BOOST_CHECK(posted(r, "IVPHELM_IPF_CNT", "1"));

  // Steady state: DESIRED_* every iteration, flags and ALLSTOP only on change.
  r = f.step();
  BOOST_CHECK(posted(r, "DESIRED_SPEED", "2"));
  BOOST_CHECK(postsOf(r, "RUNNING").empty());
  BOOST_CHECK(postsOf(r, "ACTIVE").empty());
  BOOST_CHECK(postsOf(r, "IVPHELM_ALLSTOP").empty());

  f.mail("DEPLOY", "false");
  r = f.step();
  BOOST_CHECK(posted(r, "RUNNING", "no"));
  BOOST_CHECK(posted(r, "ACTIVE", "0"));
  BOOST_CHECK(posted(r, "IVPHELM_ALLSTOP", "NothingToDo"));

  // DRIVE -> PARK: one final zero, then nothing but the state.
  f.mail("MOOS_MANUAL_OVERRIDE", "true");
  r = f.step();
  BOOST_CHECK(posted(r, "IVPHELM_STATE", "PARK"));
  BOOST_CHECK_EQUAL(postsOf(r, "DESIRED_SPEED").size(), 1u);
  BOOST_CHECK(posted(r, "IVPHELM_ALLSTOP", "ManualOverride"));
  const auto iter = r.iteration;
  r = f.step();
  BOOST_CHECK(postsOf(r, "DESIRED_SPEED").empty());
  BOOST_CHECK_EQUAL(r.iteration, iter);  // counter suspended while parked
}

BOOST_AUTO_TEST_CASE(hook_sequence_over_iterations) {
  HelmOptions o;
  o.start_in_drive = true;
  HelmFixture f("Behavior = BHV_TestSpeed\n{\n name = b\n condition = GO = 1\n}\n", o);
  BHV_TestSpeed* b = last_test_speed;
  BOOST_REQUIRE(b);
  f.step();  // idle
  f.mail("GO", 1.0);
  f.step();  // idle -> running
  f.step();  // running
  f.mail("GO", 0.0);
  f.step();  // running -> idle
  f.mail("GO", 1.0);
  f.step();  // idle -> running
  BOOST_CHECK_EQUAL(b->idle_calls, 2);
  BOOST_CHECK_EQUAL(b->run_calls, 3);
  BOOST_CHECK_EQUAL(b->idle_to_run, 2);
  BOOST_CHECK_EQUAL(b->run_to_idle, 1);
  f.mail("GO", 0.0);
  auto r = f.step();
  const auto summary = postsOf(r, "IVPHELM_SUMMARY");
  BOOST_REQUIRE_EQUAL(summary.size(), 1u);
  // Idle since t=6: the entry time as the helm's UTC time.
  BOOST_CHECK(summary[0].find("idle_bhvs=b$17979057256.00$n/a") != std::string::npos);
  BOOST_CHECK(summary[0].find("active_bhvs=none") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(allow_park_false_ignores_override) {
  HelmOptions o;
  o.start_in_drive = true;
  o.allow_park = false;
  HelmFixture f(kOne, o);
  f.step();
  f.mail("MOOS_MANUAL_OVERRIDE", "true");
  auto r = f.step();
  BOOST_CHECK(posted(r, "IVPHELM_STATE", "DRIVE"));
}

BOOST_AUTO_TEST_CASE(legacy_override_spelling_latest_wins) {
  HelmFixture f(kOne);
  f.step();
  f.helm->handleMail("MOOS_MANUAL_OVERRIDE", "false", 10);
  f.helm->handleMail("MOOS_MANUAL_OVERIDE", "true", 5);  // older: ignored
  auto r = f.step();
  BOOST_CHECK(posted(r, "IVPHELM_STATE", "DRIVE"));
  f.helm->handleMail("MOOS_MANUAL_OVERIDE", "true", 20);
  r = f.step();
  BOOST_CHECK(posted(r, "IVPHELM_STATE", "PARK"));
}

BOOST_AUTO_TEST_CASE(malconfig_on_bad_configuration) {
  {
    HelmFixture f("Behavior = BHV_TestSpeed\n{\n name = a\n pwt = -1\n}\n");
    BOOST_REQUIRE_EQUAL(f.helm->getConfigProblems().size(), 1u);
    BOOST_CHECK_EQUAL(f.helm->getConfigProblems()[0], "test.bhv: Line 4: pwt = -1");
    f.mail("MOOS_MANUAL_OVERRIDE", "false");
    auto r = f.step();
    BOOST_CHECK(posted(r, "IVPHELM_STATE", "MALCONFIG"));
    BOOST_CHECK(postsOf(r, "DESIRED_SPEED").empty());
  }
  {
    HelmFixture f(
        "Behavior = BHV_TestSpeed\n{\n name = waypt_return\n}\n"
        "Behavior = BHV_TestSpeed\n{\n name = waypt_return\n}\n");
    BOOST_REQUIRE_EQUAL(f.helm->getConfigProblems().size(), 1u);
    BOOST_CHECK_EQUAL(f.helm->getConfigProblems()[0],
                      "Duplicate behavior name found: waypt_return");
  }
  {
    HelmFixture f(
        "Behavior = BHV_TestSpeed\n{\n name = return\n}\n"
        "Behavior = BHV_TestSpeed\n{\n name = return_home\n}\n"
        "Behavior = BHV_TestSpeed\n{\n name = Return_Home\n}\n");
    BOOST_CHECK_EQUAL(f.helm->getConfigProblems().size(), 1u);  // only the prefix pair
  }
  {
    HelmFixture f("Behavior = BHV_Nope\n{\n name = a\n}\nBehavior = BHV_Null\n{\n name = b\n}\n");
    BOOST_REQUIRE_EQUAL(f.helm->getConfigProblems().size(), 2u);
    BOOST_CHECK(f.helm->getConfigProblems()[0].find("unknown behavior type: BHV_Nope") !=
                std::string::npos);
    BOOST_CHECK(f.helm->getConfigProblems()[0].find("test.bhv: Line 1") == 0);
  }
  {
    HelmFixture f("Behavior = BHV_TestSpeed\n{\n name = a\n condition = (X = 1\n}\n");
    BOOST_REQUIRE_EQUAL(f.helm->getConfigProblems().size(), 1u);
    BOOST_CHECK(f.helm->getConfigProblems()[0].find("column 1") != std::string::npos);
  }
  {
    HelmFixture f("Behavior = BHV_TestSpeed\n{\n name = a\n bogus = 1\n}\n");
    BOOST_CHECK_EQUAL(f.helm->getConfigProblems().size(), 1u);
  }
}

BOOST_AUTO_TEST_CASE(throwing_behavior_is_caught_and_all_stops) {
  HelmOptions o;
  o.start_in_drive = true;
  HelmFixture f(
      "Behavior = BHV_Thrower\n{\n name = bad\n}\n"
      "Behavior = BHV_TestSpeed\n{\n name = good\n}\n",
      o);
  // BHV_Thrower keeps the full helm domain, so it is runnable and throws.
  auto r = f.step();
  BOOST_CHECK(posted(r, "BHV_ERROR", "bad threw: boom"));
  BOOST_CHECK(posted(r, "IVPHELM_ALLSTOP", "BehaviorError"));
  BOOST_CHECK(posted(r, "DESIRED_SPEED", "0"));
  BOOST_CHECK(!r.decided);
  r = f.step();  // keeps running, stays in all-stop, does not call the thrower again
  BOOST_CHECK(postsOf(r, "BHV_ERROR").empty());
  BOOST_CHECK(posted(r, "IVPHELM_STATE", "DRIVE"));
  BOOST_CHECK(posted(r, "DESIRED_SPEED", "0"));
}

BOOST_AUTO_TEST_CASE(park_on_allstop) {
  HelmOptions o;
  o.start_in_drive = true;
  o.park_on_allstop = true;
  HelmFixture f(kOne, o);
  auto r = f.step();
  BOOST_CHECK(posted(r, "IVPHELM_ALLSTOP", "NothingToDo"));
  BOOST_CHECK(r.state == HelmState::Park);
  // The heartbeat opens an iteration, so PARK shows from the next one; it keeps its reason.
  r = f.step();
  BOOST_CHECK(posted(r, "IVPHELM_STATE", "PARK"));
  BOOST_CHECK(postsOf(r, "IVPHELM_ALLSTOP").empty());
}

BOOST_AUTO_TEST_CASE(missing_decision_variable) {
  HelmOptions o;
  o.start_in_drive = true;
  o.domain = speedCourseDomain();
  HelmFixture f("Behavior = BHV_TestSpeed\n{\n name = s\n}\n", o);
  auto r = f.step();
  BOOST_CHECK(posted(r, "IVPHELM_ALLSTOP", "MissingDecVars:course"));
  BOOST_CHECK(posted(r, "BHV_ERROR", "MissingDecVars:course"));
  BOOST_CHECK(posted(r, "DESIRED_HEADING", "0"));

  // Several missing: the original lists them last domain variable first ("speed,course"
  // for Delta's course:speed:depth domain when only depth is decided).
  HelmOptions three = o;
  three.domain.addDomain("depth", 0, 199, 200);
  HelmFixture d("Behavior = BHV_TestSpeed\n{\n name = s\n}\n", three);
  BOOST_CHECK(posted(d.step(), "BHV_ERROR", "MissingDecVars:depth,course"));

  HelmOptions opt = o;
  opt.domain = IvPDomain();
  opt.domain.addDomain("course", 0, 359, 360, true);
  opt.domain.addDomain("speed", 0, 3, 16);
  opt.helm_prefix = "FOO";
  HelmFixture g("Behavior = BHV_TestSpeed\n{\n name = s\n speed = 1.2\n}\n", opt);
  r = g.step();
  BOOST_CHECK(r.decided);
  BOOST_CHECK(posted(r, "FOO_DESIRED_SPEED", "1.2"));
  BOOST_CHECK(postsOf(r, "FOO_DESIRED_HEADING").empty());
}

BOOST_AUTO_TEST_CASE(completion_endflags_and_death) {
  HelmOptions o;
  o.start_in_drive = true;
  HelmFixture f(
      "Behavior = BHV_TestSpeed\n{\n name = once\n runs = 2\n endflag = DONE = true\n"
      " endflag = COUNT = 3\n}\n",
      o);
  auto r = f.step();
  BOOST_CHECK(postsOf(r, "DONE").empty());
  r = f.step();
  BOOST_CHECK(posted(r, "DONE", "true"));
  BOOST_CHECK(posted(r, "COUNT", "3"));
  BOOST_CHECK(posted(r, "IVPHELM_LIFE_EVENT",
                     "iter=0,time=2.00, bname=once, btype=BHV_TestSpeed, event=death,iter=2"));
  BOOST_CHECK(f.helm->getBehaviorNames().empty());
  BOOST_CHECK(postsOf(r, "IVPHELM_SUMMARY")[0].find("completed_bhvs=once$17979057252.00$n/a") !=
              std::string::npos);
}

// A behavior's post is seen by the others on the next iteration with no mail at all: the
// helm does not wait for the MOOSDB's echo (at high warps it comes an iteration late).
BOOST_AUTO_TEST_CASE(a_behavior_post_is_seen_on_the_next_iteration_without_mail) {
  HelmOptions o;
  o.start_in_drive = true;
  HelmFixture f(
      "Behavior = BHV_TestSpeed\n{\n name = first\n runs = 1\n endflag = DONE = true\n}\n"
      "Behavior = BHV_TestSpeed\n{\n name = second\n condition = DONE = true\n"
      " endflag = SECOND_RAN = yes\n runs = 1\n}\n",
      o);
  auto r = f.step();
  BOOST_CHECK(posted(r, "DONE", "true"));
  BOOST_CHECK(postsOf(r, "SECOND_RAN").empty());  // not within the same iteration
  r = f.step();
  BOOST_CHECK(posted(r, "SECOND_RAN", "yes"));
}

BOOST_AUTO_TEST_CASE(perpetual_posts_endflags_each_completion) {
  HelmOptions o;
  o.start_in_drive = true;
  HelmFixture f(
      "Behavior = BHV_TestSpeed\n{\n name = p\n perpetual = true\n duration = 2\n"
      " endflag = TIMEOUT = yes\n duration_status = LEFT\n}\n",
      o);
  auto r = f.step();  // t=1: clock starts
  BOOST_CHECK(posted(r, "LEFT", "2"));
  r = f.step();  // t=2
  BOOST_CHECK(posted(r, "LEFT", "1"));
  r = f.step();  // t=3: times out
  BOOST_CHECK(posted(r, "TIMEOUT", "yes"));
  BOOST_CHECK_EQUAL(f.helm->getBehaviorNames().size(), 1u);
  r = f.step();  // runs again, clock restarted
  BOOST_CHECK(r.decided);
  f.step();
  r = f.step();
  BOOST_CHECK(posted(r, "TIMEOUT", "yes"));  // repeatable: not filtered
}

BOOST_AUTO_TEST_CASE(duration_reset_and_idle_decay) {
  HelmOptions o;
  o.start_in_drive = true;
  HelmFixture f(
      "Behavior = BHV_TestSpeed\n{\n name = d\n duration = 3\n duration_reset = RST=true\n"
      " endflag = GONE = 1\n}\n",
      o);
  f.step();  // t=1 start
  f.step();  // t=2
  f.mail("RST", "true");
  auto r = f.step();  // t=3 reset
  BOOST_CHECK(postsOf(r, "GONE").empty());
  f.step();
  f.step();
  r = f.step();  // t=6: 3 s since reset
  BOOST_CHECK(posted(r, "GONE", "1"));

  HelmFixture g(
      "Behavior = BHV_TestSpeed\n{\n name = d\n duration = 2\n duration_idle_decay = false\n"
      " condition = GO = 1\n endflag = GONE = 1\n}\n",
      o);
  g.mail("GO", 1.0);
  g.step();  // t=1 start
  g.mail("GO", 0.0);
  for (int i = 0; i < 5; ++i) BOOST_CHECK(postsOf(g.step(), "GONE").empty());
  g.mail("GO", 1.0);
  g.step();
  r = g.step();
  BOOST_CHECK(posted(r, "GONE", "1"));
}

BOOST_AUTO_TEST_CASE(updates_apply_in_the_same_iteration) {
  HelmOptions o;
  o.start_in_drive = true;
  HelmFixture f("Behavior = BHV_TestSpeed\n{\n name = waypt_return\n updates = UPD\n}\n", o);
  auto r = f.step();
  BOOST_CHECK(posted(r, "DESIRED_SPEED", "1"));
  f.mail("UPD", "speed = 2.4 # say=hi");
  r = f.step();
  BOOST_CHECK(posted(r, "DESIRED_SPEED", "2.4"));
  BOOST_CHECK(posted(r, "SAID", "hi"));
  f.mail("UPD", "speed=fast");
  r = f.step();
  BOOST_CHECK(posted(r, "BHV_WARNING",
                     "Faulty update for behavior: WAYPT_RETURN. Bad parameter(s): speed."));
  BOOST_CHECK(posted(r, "DESIRED_SPEED", "2.4"));
  f.mail("UPD", "name=other # speed=0.2");  // addressed elsewhere
  r = f.step();
  BOOST_CHECK(posted(r, "DESIRED_SPEED", "2.4"));
}

BOOST_AUTO_TEST_CASE(post_mapping_and_duplication_filter) {
  HelmOptions o;
  o.start_in_drive = true;
  HelmFixture f(
      "Behavior = BHV_TestSpeed\n{\n name = a\n say = x\n post_mapping = SAID, HEARD\n}\n"
      "Behavior = BHV_TestSpeed\n{\n name = b\n say = x\n post_mapping = SAID,SILENT\n}\n"
      "Behavior = BHV_TestSpeed\n{\n name = c\n say = x\n}\n",
      o);
  auto r = f.step();
  BOOST_CHECK(posted(r, "HEARD", "x"));
  BOOST_CHECK_EQUAL(postsOf(r, "SAID").size(), 1u);  // c only; b is silenced
  r = f.step();
  BOOST_CHECK(postsOf(r, "HEARD").empty());  // same value again: filtered
  BOOST_CHECK(postsOf(r, "SAID").empty());
  f.mail("HELM_MAP_CLEAR", "1");
  r = f.step();
  BOOST_CHECK(posted(r, "HEARD", "x"));
}

// A spawned behavior (template avd_ + name=ben: avd_ben) takes later updates that name it
// either way, as the original's contact behaviors do (CONTACT_INFO name=ben after the spawn).
BOOST_AUTO_TEST_CASE(spawned_behavior_takes_updates_by_its_short_name) {
  HelmOptions o;
  o.start_in_drive = true;
  HelmFixture f(
      "Behavior = BHV_TestSpeed\n{\n name = avd_\n templating = spawn\n updates = INFO\n}\n", o);
  f.mail("INFO", "name=ben # speed=2");
  auto r = f.step();
  BOOST_CHECK(posted(r, "DESIRED_SPEED", "2"));
  f.mail("INFO", "name=ben # speed=1");
  r = f.step();
  BOOST_CHECK(posted(r, "DESIRED_SPEED", "1"));
  BOOST_CHECK_EQUAL(f.helm->getBehaviorNames().size(), 1u);
  f.mail("INFO", "name=avd_ben # speed=3");
  BOOST_CHECK(posted(f.step(), "DESIRED_SPEED", "3"));
}

BOOST_AUTO_TEST_CASE(spawning_from_templates) {
  HelmOptions o;
  o.start_in_drive = true;
  HelmFixture f(
      "Behavior = BHV_TestSpeed\n{\n name = tmp\n templating = spawn\n updates = SPAWN\n"
      " spawnflag = SPAWNED = $[BHVNAME]\n runs = 2\n}\n",
      o);
  BOOST_CHECK(f.helm->getConfigProblems().empty());
  BOOST_CHECK(f.helm->getBehaviorNames().empty());
  auto r = f.step();
  BOOST_CHECK(posted(r, "IVPHELM_ALLSTOP", "NothingToDo"));
  f.mail("SPAWN", "name=tmp_a # speed=2");
  r = f.step();
  BOOST_CHECK(posted(r, "IVPHELM_LIFE_EVENT",
                     "iter=0,time=2.00, bname=tmp_a, btype=BHV_TestSpeed, event=spawn, "
                     "seed=name=tmp_a # speed=2,iter=2"));
  BOOST_CHECK(posted(r, "DESIRED_SPEED", "2"));
  BOOST_CHECK((postsOf(r, "SPAWNED") == std::vector<std::string>{"tmp_a"}));
  f.mail("SPAWN", "name=tmp_b # foo=bar");
  r = f.step();
  BOOST_CHECK(posted(r, "IVPHELM_LIFE_EVENT",
                     "iter=0,time=3.00, bname=tmp_b, btype=BHV_TestSpeed, event=abort, "
                     "seed=name=tmp_b # foo=bar,iter=3"));
  // tmp_a completed after its second run and died; its name may be spawned again.
  BOOST_CHECK(f.helm->getBehaviorNames().empty());
  f.mail("SPAWN", "name=tmp_a");
  r = f.step();
  BOOST_CHECK_EQUAL(f.helm->getBehaviorNames().size(), 1u);

  // A name that does not extend the template's is appended to it, as the original's Echo
  // spawns bng-line-B0 from the template bng-line- and name=B0; an update naming the
  // spawned behavior by its full name reaches it and spawns nothing more.
  f.mail("SPAWN", "name=_c # speed=3");
  r = f.step();
  BOOST_CHECK(posted(r, "IVPHELM_LIFE_EVENT",
                     "iter=0,time=5.00, bname=tmp_c, btype=BHV_TestSpeed, event=spawn, "
                     "seed=name=_c # speed=3,iter=5"));
  BOOST_CHECK((postsOf(r, "SPAWNED") == std::vector<std::string>{"tmp_c"}));
  f.mail("SPAWN", "name=tmp_c # speed=1");
  r = f.step();  // tmp_c's second run: it completes
  const auto events = postsOf(r, "IVPHELM_LIFE_EVENT");
  BOOST_REQUIRE_EQUAL(events.size(), 1u);
  BOOST_CHECK_NE(events[0].find("bname=tmp_c, btype=BHV_TestSpeed, event=death"),
                 std::string::npos);

  // Without templating an update with a new name spawns nothing.
  HelmFixture g("Behavior = BHV_TestSpeed\n{\n name = plain\n updates = SPAWN\n}\n", o);
  g.mail("SPAWN", "name=other");
  g.step();
  BOOST_CHECK_EQUAL(g.helm->getBehaviorNames().size(), 1u);
}

BOOST_AUTO_TEST_CASE(modes_posted_and_used_by_conditions) {
  HelmOptions o;
  o.start_in_drive = true;
  HelmFixture f(
      "initialize DEPLOY = false, RETURN = false\n"
      "set MODE = ACTIVE {\n DEPLOY = true\n} INACTIVE\n"
      "set MODE = SURVEYING {\n MODE = ACTIVE\n RETURN != true\n} RETURNING\n"
      "Behavior = BHV_TestSpeed\n{\n name = survey\n condition = MODE == SURVEYING\n"
      " speed = 2\n}\n"
      "Behavior = BHV_TestSpeed\n{\n name = ret\n condition = MODE == RETURNING\n speed = 1\n}\n",
      o);
  auto r = f.step();
  BOOST_CHECK(posted(r, "MODE", "INACTIVE"));
  BOOST_CHECK(
      posted(r, "IVPHELM_MODESET", "---,ACTIVE#---,INACTIVE#ACTIVE,SURVEYING#ACTIVE,RETURNING"));
  // The variables of behavior conditions and flags; the mode declarations' are not listed.
  BOOST_CHECK(posted(r, "IVPHELM_STATEVARS", "MODE"));
  BOOST_CHECK((auxOf(r, "MODE") == std::vector<std::string>{"HELM_MODE"}));
  f.mail("DEPLOY", "true");
  r = f.step();
  BOOST_CHECK(posted(r, "MODE", "ACTIVE:SURVEYING"));
  BOOST_CHECK(posted(r, "DESIRED_SPEED", "2"));
  const auto summary = postsOf(r, "IVPHELM_SUMMARY");
  BOOST_CHECK(summary[0].find("modes=MODE@ACTIVE:SURVEYING") != std::string::npos);
  f.mail("RETURN", "true");
  r = f.step();
  BOOST_CHECK(posted(r, "MODE", "ACTIVE:RETURNING"));
  BOOST_CHECK(posted(r, "DESIRED_SPEED", "1"));
  BOOST_CHECK(posted(r, "IVPHELM_BHV_ACTIVE", "ret"));
  BOOST_CHECK(posted(r, "IVPHELM_BHV_IDLE", "survey"));
  BOOST_CHECK(posted(r, "IVPHELM_ITER", "3"));
  r = f.step();
  BOOST_CHECK(postsOf(r, "MODE").empty());  // unchanged
  BOOST_CHECK(postsOf(r, "IVPHELM_BHV_ACTIVE").empty());
  // The helm never registers for its mode variables.
  const auto regs = f.helm->getRegistrations();
  BOOST_CHECK(std::find(regs.begin(), regs.end(), "MODE") == regs.end());
  BOOST_CHECK(std::find(regs.begin(), regs.end(), "DEPLOY") != regs.end());
}

BOOST_AUTO_TEST_CASE(summary_is_journaled) {
  HelmOptions o;
  o.start_in_drive = true;
  HelmFixture f("Behavior = BHV_TestSpeed\n{\n name = s\n speed = 2\n}\n", o);
  const std::string first = postsOf(f.step(), "IVPHELM_SUMMARY")[0];
  // Every field of the original's, in its order.
  std::vector<std::string> keys;
  for (const auto& field : parseStringQ(first, ','))
    keys.push_back(field.substr(0, field.find('=')));
  const std::vector<std::string> expect = {
      "iter",           "utc_time",     "ofnum",       "total_pcs_formed", "total_pcs_cached",
      "warnings",       "solve_time",   "create_time", "max_create_time",  "max_solve_time",
      "max_loop_time",  "loop_time",    "var",         "halted",           "active_goal",
      "modes",          "running_bhvs", "active_bhvs", "disabled_bhvs",    "idle_bhvs",
      "completed_bhvs", "ivpdomain",    "halt_msg"};
  BOOST_CHECK(keys == expect);
  BOOST_CHECK(first.rfind("iter=1,utc_time=17979057251.00,ofnum=1,total_pcs_formed=16,", 0) == 0);
  BOOST_CHECK(first.find(",var=speed:2,halted=false,active_goal=true,modes=none,running_bhvs=none,"
                         "active_bhvs=s$17979057251.00$100.00000$16$") != std::string::npos);
  BOOST_CHECK(first.find("$n/a$1$$,disabled_bhvs=none,idle_bhvs=none,completed_bhvs=none,"
                         "ivpdomain=\"speed,0,3,16\",halt_msg=none") != std::string::npos);
  // Later ones: iter and utc_time, and what changed.
  BOOST_CHECK_EQUAL(postsOf(f.step(), "IVPHELM_SUMMARY")[0], "iter=2,utc_time=17979057252.00");
  f.mail("IVPHELM_REJOURNAL", "true");
  auto full = postsOf(f.step(), "IVPHELM_SUMMARY")[0];
  BOOST_CHECK(full.find("var=speed:2") != std::string::npos);
  BOOST_CHECK(full.find("ivpdomain=") != std::string::npos);
}

// The decision journals as one group; no function means no decision ("varbalk").
BOOST_AUTO_TEST_CASE(summary_var_group_and_varbalk) {
  HelmOptions o;
  o.start_in_drive = true;
  o.domain = speedCourseDomain();
  o.domain.setVarOptional("course", true);
  HelmFixture f("Behavior = BHV_TestSpeed\n{\n name = s\n condition = GO = 1\n}\n", o);
  f.mail("GO", 1.0);
  auto r = f.step();
  BOOST_CHECK(postsOf(r, "IVPHELM_SUMMARY")[0].find(",var=course:varbalk,var=speed:1,") !=
              std::string::npos);
  f.mail("GO", 0.0);
  r = f.step();
  const std::string s = postsOf(r, "IVPHELM_SUMMARY")[0];
  BOOST_CHECK(s.find("ofnum=0,total_pcs_formed=0,") != std::string::npos);
  BOOST_CHECK(s.find("var=course:varbalk,var=speed:varbalk,active_goal=false") !=
              std::string::npos);
}

BOOST_AUTO_TEST_CASE(deferred_initialize) {
  HelmFixture f(
      "initialize_ A = 1\ninitialize_ B = x\nBehavior = BHV_TestSpeed\n{\n name = s\n}\n");
  f.step();
  f.mail("A", 7.0);
  auto r = f.step();
  BOOST_CHECK(postsOf(r, "A").empty());
  BOOST_CHECK(posted(r, "B", "x"));
  bool ok = false;
  BOOST_CHECK_EQUAL(f.helm->getInfoBuffer().dQuery("A", ok), 7.0);
}

BOOST_AUTO_TEST_CASE(nostarve_fails_the_behavior) {
  HelmOptions o;
  o.start_in_drive = true;
  HelmFixture f("Behavior = BHV_TestSpeed\n{\n name = s\n nostarve = NAV_X, 2\n}\n", o);
  f.mail("NAV_X", 1.0);
  auto r = f.step();
  BOOST_CHECK(r.decided);
  r = f.step();
  BOOST_CHECK(r.decided);  // 2 s old: still fresh enough
  r = f.step();            // 3 s old
  BOOST_CHECK(posted(r, "IVPHELM_ALLSTOP", "BehaviorError"));
  BOOST_CHECK_EQUAL(postsOf(r, "BHV_ERROR").size(), 1u);
}

// Guide §5.7: a standby helm takes over after N seconds without another helm's heartbeat
// (DRIVE+), and the primary, seeing it, stops once (DISABLED) and falls silent.
BOOST_AUTO_TEST_CASE(standby_takeover_and_disabled_primary) {
  const char* bhv =
      "initialize DEPLOY = true\n"
      "Behavior = BHV_TestSpeed\n{\n name = s\n condition = DEPLOY = true\n speed = 2\n}\n";
  HelmFixture primary(bhv);
  HelmOptions o;
  o.standby = 2;
  HelmFixture standby(bhv, o);

  primary.mail("MOOS_MANUAL_OVERRIDE", "false");
  standby.mail("MOOS_MANUAL_OVERRIDE", "false");
  standby.mail("DEPLOY", "true");
  for (int i = 0; i < 3; ++i) {
    auto p = primary.step();
    BOOST_CHECK(posted(p, "IVPHELM_STATE", "DRIVE"));
    standby.mail("IVPHELM_STATE", "DRIVE");
    auto s = standby.step();
    BOOST_CHECK(posted(s, "IVPHELM_STATE", "STANDBY"));
    BOOST_CHECK(postsOf(s, "DESIRED_SPEED").empty());
    BOOST_CHECK(postsOf(s, "DEPLOY").empty());  // no initialize from a standby helm
    primary.mail("IVPHELM_STATE", "STANDBY");
  }
  // The primary hangs: its last heartbeat arrived at t=2. A 2 s gap is tolerated (t=4),
  // 3 s is not (t=5).
  BOOST_CHECK(posted(standby.step(), "IVPHELM_STATE", "STANDBY"));
  auto s = standby.step();
  BOOST_CHECK(posted(s, "IVPHELM_STATE", "DRIVE+"));
  BOOST_CHECK(posted(s, "DESIRED_SPEED", "2"));
  // Take-over is irreversible, whatever the primary posts when it wakes.
  standby.mail("IVPHELM_STATE", "DRIVE");
  s = standby.step();
  BOOST_CHECK(posted(s, "IVPHELM_STATE", "DRIVE+"));

  primary.step();  // its pending iteration
  primary.mail("IVPHELM_STATE", "DRIVE+");
  auto p = primary.step();
  BOOST_CHECK(posted(p, "IVPHELM_STATE", "DISABLED"));
  BOOST_CHECK(posted(p, "DESIRED_SPEED", "0"));
  // The original's reason (fixture log s11_kilo_hang).
  BOOST_CHECK(posted(p, "IVPHELM_ALLSTOP", "DisabledByStandbyHelm"));
  BOOST_CHECK(p.state == HelmState::Disabled);
  primary.mail("MOOS_MANUAL_OVERRIDE", "false");
  p = primary.step();
  BOOST_CHECK(p.posts.empty());
}

BOOST_AUTO_TEST_CASE(standby_takes_over_parked_under_manual_override) {
  HelmOptions o;
  o.standby = 1;
  HelmFixture f("Behavior = BHV_TestSpeed\n{\n name = s\n}\n", o);
  f.mail("MOOS_MANUAL_OVERRIDE", "true");
  f.step();
  auto r = f.step();
  r = f.step();
  BOOST_CHECK(posted(r, "IVPHELM_STATE", "PARK+"));
  f.mail("MOOS_MANUAL_OVERRIDE", "false");
  r = f.step();
  BOOST_CHECK(posted(r, "IVPHELM_STATE", "DRIVE+"));
}

// Random .bhv text and mail never crash the reader or the engine.
BOOST_AUTO_TEST_CASE(garbage_never_crashes) {
  const std::vector<std::string> pieces = {"Behavior = BHV_TestSpeed",
                                           "{",
                                           "}",
                                           "name = x",
                                           "condition = (A = 1",
                                           "set MODE = M {",
                                           "} E",
                                           "initialize A = 1",
                                           "updates = U",
                                           "templating = spawn",
                                           "duration = 1e999",
                                           "pwt = 1e999",
                                           "speed = -3",
                                           "= =",
                                           "((((",
                                           "endflag = A",
                                           "MODE = M",
                                           "\x01\xff",
                                           "post_mapping = A,SILENT",
                                           "nostarve = A, 0.5",
                                           "perpetual = true",
                                           "runs = 1"};
  unsigned int seed = 12345;
  auto next = [&seed] { return seed = seed * 1103515245u + 12345u; };
  for (int round = 0; round < 300; ++round) {
    std::string text;
    const int lines = 1 + static_cast<int>(next() % 25);
    for (int i = 0; i < lines; ++i) text += pieces[next() % pieces.size()] + "\n";
    HelmOptions o;
    o.start_in_drive = true;
    HelmFixture f(text, o);
    for (int i = 0; i < 5; ++i) {
      f.mail("A", std::to_string(next() % 3));
      f.mail("U", "name=x" + std::to_string(next() % 3) + " # speed=" + std::to_string(next() % 4));
      f.step();
    }
  }
  BOOST_CHECK(true);
}

// hold_on_app: onHelmStart() posts wait until every named app shows up in DB_CLIENTS.
BOOST_AUTO_TEST_CASE(hold_on_app_delays_startup_posts) {
  HelmOptions o;
  o.start_in_drive = true;
  o.hold_on_apps = {"pBasicContactMgr", "pTaskManager"};
  HelmFixture f("Behavior = BHV_TestSpeed\n{\n name = s\n start_say = hello\n}\n", o);
  const auto regs = f.helm->getRegistrations();
  BOOST_CHECK(std::find(regs.begin(), regs.end(), "DB_CLIENTS") != regs.end());
  auto r = f.step();
  BOOST_CHECK(postsOf(r, "STARTED").empty());
  BOOST_CHECK(r.decided);  // the behaviors themselves run
  f.mail("DB_CLIENTS", "pHelmIvP,pBasicContactMgr");
  r = f.step();
  BOOST_CHECK(postsOf(r, "STARTED").empty());
  f.mail("DB_CLIENTS", "pHelmIvP,pBasicContactMgr,pTaskManager");
  r = f.step();
  BOOST_CHECK((postsOf(r, "STARTED") == std::vector<std::string>{"hello"}));
  r = f.step();
  BOOST_CHECK(postsOf(r, "STARTED").empty());

  HelmOptions plain;
  plain.start_in_drive = true;
  HelmFixture g("Behavior = BHV_TestSpeed\n{\n name = s\n start_say = hello\n}\n", plain);
  BOOST_CHECK((postsOf(g.step(), "STARTED") == std::vector<std::string>{"hello"}));
}

// The order of one DRIVE iteration's posts, as in the original's logs: the heartbeat, mode
// and counts, IVPHELM_ITER, each behavior's posts and function, the life events, the summary
// and counts, the state lists, the all-stop reason, the decision and the timings.
BOOST_AUTO_TEST_CASE(iteration_posts_come_in_the_originals_order) {
  HelmOptions o;
  o.start_in_drive = true;
  HelmFixture f(
      "initialize DEPLOY = true\n"
      "set MODE = ACTIVE {\n DEPLOY = true\n} INACTIVE\n"
      "Behavior = BHV_TestSpeed\n{\n name = s\n condition = MODE == ACTIVE\n say = hi\n"
      " updates = S_UPD\n endflag = DONE = 1\n}\n",
      o);
  const auto r = f.step();
  std::vector<std::string> order;
  for (const auto& var : postOrder(r))
    if (order.empty() || order.back() != var) order.push_back(var);
  const std::vector<std::string> expect = {"DEPLOY",
                                           "IVPHELM_DOMAIN",
                                           "IVPHELM_MODESET",
                                           "PLOGGER_CMD",
                                           "IVPHELM_BHV_ACTIVE_CNT",
                                           "IVPHELM_BHV_RUNNING_CNT",
                                           "IVPHELM_BHV_IDLE_CNT",
                                           "IVPHELM_BHV_DISABLED_CNT",
                                           "IVPHELM_STATE",
                                           "MODE",
                                           "IVPHELM_BHV_CNT",
                                           "IVPHELM_BHV_CNT_EVER",
                                           "IVPHELM_ITER",
                                           "SAID",
                                           "BHV_IPF",
                                           "IVPHELM_STATEVARS",
                                           "IVPHELM_LIFE_EVENT",
                                           "IVPHELM_SUMMARY",
                                           "IVPHELM_IPF_CNT",
                                           "IVPHELM_TOTAL_PCS_FORMED",
                                           "IVPHELM_TOTAL_PCS_CACHED",
                                           "IVPHELM_BHV_ACTIVE",
                                           "IVPHELM_BHV_ACTIVE_CNT",
                                           "IVPHELM_ALLSTOP",
                                           "DESIRED_SPEED",
                                           "IVPHELM_CREATE_CPU",
                                           "IVPHELM_LOOP_CPU",
                                           "IVPHELM_UPDATEVARS"};
  BOOST_CHECK_EQUAL_COLLECTIONS(order.begin(), order.end(), expect.begin(), expect.end());
  BOOST_CHECK(posted(r, "IVPHELM_STATEVARS", "DONE,MODE"));
  BOOST_CHECK(posted(r, "IVPHELM_UPDATEVARS", "s=S_UPD"));
}

// Source-aux as the original's: "<iter>:<behavior>" on behavior posts, "<behavior>" on
// BHV_IPF, HELM_VAR_INIT, HELM_MODE, HELM_STARTUP_MSG, nothing on the helm's own.
BOOST_AUTO_TEST_CASE(posts_carry_the_originals_source_aux) {
  HelmOptions o;
  o.start_in_drive = true;
  HelmFixture f(
      "initialize DEPLOY = true\n"
      "set MODE = ACTIVE {\n DEPLOY = true\n} INACTIVE\n"
      "Behavior = BHV_TestSpeed\n{\n name = s\n say = hi\n start_say = hello\n"
      " configflag = CFG = 1\n}\n",
      o);
  auto r = f.step();
  BOOST_CHECK((auxOf(r, "DEPLOY") == std::vector<std::string>{"HELM_VAR_INIT"}));
  BOOST_CHECK((auxOf(r, "MODE") == std::vector<std::string>{"HELM_MODE"}));
  BOOST_CHECK((auxOf(r, "STARTED") == std::vector<std::string>{"HELM_STARTUP_MSG"}));
  BOOST_CHECK((auxOf(r, "CFG") == std::vector<std::string>{"1:s"}));
  BOOST_CHECK((auxOf(r, "SAID") == std::vector<std::string>{"1:s"}));
  BOOST_CHECK((auxOf(r, "BHV_IPF") == std::vector<std::string>{"s"}));
  for (const char* own : {"IVPHELM_STATE", "IVPHELM_ITER", "IVPHELM_SUMMARY", "DESIRED_SPEED"})
    BOOST_CHECK((auxOf(r, own) == std::vector<std::string>{""}));
  f.mail("HELM_MAP_CLEAR", "1");
  r = f.step();
  BOOST_CHECK((auxOf(r, "SAID") == std::vector<std::string>{"2:s"}));
}

// BHV_IPF is the function in the original's form: it reads back to the same pieces.
BOOST_AUTO_TEST_CASE(bhv_ipf_is_the_function_in_the_originals_packets) {
  HelmOptions o;
  o.start_in_drive = true;
  HelmFixture f("Behavior = BHV_TestSpeed\n{\n name = s\n speed = 2\n pwt = 150\n}\n", o);
  f.step();
  const auto r = f.step();
  const auto packets = postsOf(r, "BHV_IPF");
  BOOST_REQUIRE_EQUAL(packets.size(), 1u);
  BOOST_CHECK(
      packets[0].rfind("P,s^2,1,1,H,3,2:s,1,16,1,150,D,speed;0;3;16,G,15,F,0,0,0,90.,", 0) == 0);
  IvPFunctionPacketJoiner joiner;
  std::string id, encoded, err;
  BOOST_REQUIRE(joiner.add(packets[0], id, encoded, err));
  std::unique_ptr<IvPFunction> ipf(StringToIvPFunction(encoded, err));
  BOOST_REQUIRE_MESSAGE(ipf, err);
  BOOST_CHECK_EQUAL(ipf->getPWT(), 150);
  double at_two = 0, at_three = 0;
  BOOST_REQUIRE(ipf->evalPoint({2.0}, at_two));
  BOOST_REQUIRE(ipf->evalPoint({3.0}, at_three));
  BOOST_CHECK_EQUAL(at_two, 100);
  BOOST_CHECK_EQUAL(at_three, 95);
}

BOOST_AUTO_TEST_CASE(malconfig_names_each_problem_on_bhv_error) {
  HelmFixture f(
      "Behavior = BHV_TestSpeed\n{\n name = a\n pwt = -1\n}\n"
      "Behavior = BHV_TestSpeed\n{\n name = b\n speed = fast\n}\n");
  auto r = f.step();
  BOOST_CHECK(posted(r, "IVPHELM_STATE", "MALCONFIG"));
  BOOST_CHECK(
      (postsOf(r, "BHV_ERROR") ==
       std::vector<std::string>{"test.bhv: Line 4: pwt = -1", "test.bhv: Line 9: speed = fast"}));
  r = f.step();
  BOOST_CHECK(postsOf(r, "BHV_ERROR").empty());
  BOOST_CHECK(posted(r, "IVPHELM_STATE", "MALCONFIG"));
}

// A primary in MALCONFIG never drives: its heartbeat keeps no standby waiting, and once the
// standby drives it bows out without posting an all-stop.
BOOST_AUTO_TEST_CASE(standby_takes_over_from_a_malconfig_primary) {
  HelmFixture primary("Behavior = BHV_TestSpeed\n{\n name = a\n pwt = -1\n}\n");
  HelmOptions o;
  o.standby = 2;
  HelmFixture standby("Behavior = BHV_TestSpeed\n{\n name = s\n speed = 2\n}\n", o);
  standby.mail("MOOS_MANUAL_OVERRIDE", "false");
  HelmIterationResult s;
  // Counted from the standby's own start (t=1): 2 s are tolerated, 3 s (t=4) are not.
  for (int i = 0; i < 4; ++i) {
    BOOST_CHECK(posted(primary.step(), "IVPHELM_STATE", "MALCONFIG"));
    standby.mail("IVPHELM_STATE", "MALCONFIG");
    s = standby.step();
    BOOST_CHECK(posted(s, "IVPHELM_STATE", i < 3 ? "STANDBY" : "DRIVE+"));
  }
  BOOST_CHECK(posted(s, "DESIRED_SPEED", "2"));
  primary.mail("IVPHELM_STATE", "DRIVE+");
  const auto p = primary.step();
  BOOST_CHECK(posted(p, "IVPHELM_STATE", "DISABLED"));
  BOOST_CHECK(postsOf(p, "DESIRED_SPEED").empty());
}
