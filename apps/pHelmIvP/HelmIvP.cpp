#include "HelmIvP.h"

#include <algorithm>
#include <cmath>
#include <iostream>

#include "BehaviorFileReader.h"
#include "BehaviorLibraryLoader.h"
#include "HelmDomainLine.h"
#include "HelmReport.h"
#include "MBUtils.h"

HelmIvP::HelmIvP() {
  PostPidOnConnect();  // the original helm posts PHELMIVP_PID (fixture logs)
  SetAppSynopsis(
      "The IvP Helm: runs the behaviors of one or more .bhv files each iteration and "
      "publishes the reconciled decision (DESIRED_HEADING, DESIRED_SPEED, ...).\n"
      "Behavior files may also be named on the command line, in any position:\n"
      "  pHelmIvP file.moos [file.bhv]...[file.bhv]");
  declareParams();
  declareInterface();
}

void HelmIvP::addBehaviorFile(const std::string& path) {
  if (std::find(m_bhv_files.begin(), m_bhv_files.end(), path) == m_bhv_files.end())
    m_bhv_files.push_back(path);
}

void HelmIvP::declareParams() {
  ParamTable& t = Params();
  t.add(
      "behaviors", "file.bhv", "", "a behavior file (may be repeated; duplicates are ignored)",
      [this](const std::string& v, std::string&) {
        addBehaviorFile(stripBlankEnds(v));
        return true;
      },
      true);
  auto add_dir = [this](const std::string& v, std::string&) {
    m_behavior_dirs.push_back(stripBlankEnds(v));
    return true;
  };
  t.add("behavior_dir", "directory", "", "a directory of behavior libraries (repeatable)", add_dir,
        true);
  t.add("ivp_behavior_dir", "directory", "", "same as behavior_dir", add_dir, true);
  t.add(
      "domain", "name:low:high:points[:optional]", "",
      "one decision variable of the helm's domain (repeatable, at least one)",
      [this](const std::string& v, std::string& why) {
        return addHelmDomainLine(m_options.domain, v, why);
      },
      true);
  t.add("ok_skew", "seconds or any", "60", "mail more skewed than this is ignored",
        [this](const std::string& v, std::string& why) {
          if (tolower(stripBlankEnds(v)) == "any") {
            m_ok_skew = -1;
            return true;
          }
          if (setNonNegDoubleOnString(m_ok_skew, v)) return true;
          why = "expected a non-negative number of seconds or 'any'";
          return false;
        });
  t.add("start_in_drive", m_options.start_in_drive, "start in DRIVE rather than PARK");
  t.add("allow_park", m_options.allow_park, "false: once in DRIVE the helm cannot be parked");
  t.add("park_on_allstop", m_options.park_on_allstop, "park on an all-stop event");
  t.add("other_override_var", m_options.other_override_vars,
        "another variable treated like MOOS_MANUAL_OVERRIDE");
  t.add("helm_prefix", m_options.helm_prefix, "prefix of the decision outputs (FOO_DESIRED_*)");
  t.add(
      "hold_on_app", "app[,app...]", "",
      "apps to see in DB_CLIENTS before behaviors' start-up mail is released (repeatable)",
      [this](const std::string& v, std::string&) {
        for (const auto& app : parseString(v, ','))
          if (!stripBlankEnds(app).empty()) m_options.hold_on_apps.push_back(stripBlankEnds(app));
        return true;
      },
      true);
  t.add("standby", "seconds", "off",
        "be a standby helm: take over after this long without another helm's IVPHELM_STATE",
        [this](const std::string& v, std::string& why) {
          if (setPosDoubleOnString(m_options.standby, v)) return true;
          why = "expected a positive number of seconds";
          return false;
        });
  t.add("verbose", "verbose|terse|quiet", "terse", "terminal output per iteration",
        [this](const std::string& v, std::string& why) {
          const std::string mode = tolower(stripBlankEnds(v));
          if (mode == "true") {
            m_verbose = "verbose";
            return true;
          }
          if (mode == "false") {
            m_verbose = "terse";
            return true;
          }
          if (mode != "verbose" && mode != "terse" && mode != "quiet") {
            why = "expected verbose, terse or quiet";
            return false;
          }
          m_verbose = mode;
          return true;
        });
}

void HelmIvP::declareInterface() {
  Interface()
      .subscribes("MOOS_MANUAL_OVERRIDE", "true parks the helm, false puts it in DRIVE")
      .subscribes("MOOS_MANUAL_OVERIDE", "legacy spelling of MOOS_MANUAL_OVERRIDE")
      .subscribes("HELM_VERBOSE", "verbose, terse or quiet, at run time")
      .subscribes("HELM_MAP_CLEAR", "any value clears the duplication filter")
      .subscribes("IVPHELM_REJOURNAL", "the next IVPHELM_SUMMARY is complete")
      .subscribes("<behavior variables>", "conditions, updates, nostarve and info variables")
      .subscribes("DB_CLIENTS", "the connected apps, for hold_on_app")
      .subscribes("IVPHELM_STATE", "another helm's heartbeat (standby helm, ch. 5.7)")
      .publishes("IVPHELM_STATE", "DRIVE, PARK, MALCONFIG, STANDBY, DRIVE+, PARK+, DISABLED")
      .publishes("IVPHELM_ALLSTOP", "clear, or why the helm posts all-stop values")
      .publishes("IVPHELM_SUMMARY", "iteration summary for uHelmScope (journaled)")
      .publishes("IVPHELM_DOMAIN", "the decision domain, once")
      .publishes("IVPHELM_MODESET", "the mode declarations, once")
      .publishes("IVPHELM_STATEVARS", "the variables behavior conditions and flags use")
      .publishes("IVPHELM_UPDATEVARS", "behavior=updates-variable for each behavior")
      .publishes("IVPHELM_LIFE_EVENT", "behavior spawn, death and abort events")
      .publishes("IVPHELM_ITER", "the helm iteration, each DRIVE iteration")
      .publishes("IVPHELM_BHV_ACTIVE, _RUNNING, _IDLE", "behaviors in each state, on change")
      .publishes("IVPHELM_BHV_*_CNT, IVPHELM_BHV_CNT, _CNT_EVER", "behavior counts, on change")
      .publishes("DESIRED_<VAR>", "the decision per domain variable (course: DESIRED_HEADING)")
      .publishes("IVPHELM_IPF_CNT", "IvP functions in this iteration's solve")
      .publishes("IVPHELM_TOTAL_PCS_FORMED, _CACHED", "their pieces")
      .publishes("IVPHELM_CREATE_CPU", "seconds behaviors spent building functions")
      .publishes("IVPHELM_LOOP_CPU", "seconds for building and solving")
      .publishes("BHV_IPF", "each active behavior's IvP function, in the original's packets")
      .publishes("BHV_WARNING", "behavior warnings")
      .publishes("BHV_ERROR", "behavior errors (all-stop) and each MALCONFIG problem")
      .publishes("PLOGGER_CMD", "COPY_FILE_REQUEST for each behavior file");
}

bool HelmIvP::OnStartUp() {
  AppCastingMOOSApp::OnStartUp();
  std::cout << "The IvP Helm (pHelmIvP) is starting....\n";
  m_options.ownship = m_host_community.empty() ? GetCommunityName() : m_host_community;

  std::cout << "Loading behavior dynamic libraries....\n";
  LibraryLoadReport loads;
  for (const auto& dir : behaviorSearchPath(m_behavior_dirs))
    loadBehaviorDirectory(dir, m_registry, loads);
  for (const auto& line : loads.lines) std::cout << line << "\n";
  for (const auto& error : loads.errors) {
    std::cout << "  Problem: " << error << "\n";
    reportEvent("Behavior library problem: " + error);
  }
  std::cout << "Loading behavior dynamic libraries - FINISHED.\n";

  BehaviorFile file;
  BehaviorFileReader reader(file);
  std::cout << "Number of behavior files: " << m_bhv_files.size() << "\n";
  for (const auto& path : m_bhv_files) {
    std::cout << "Processing Behavior File: " << path << " START\n";
    if (reader.readFile(path)) std::cout << "  Successfully found file: " << path << "\n";
    std::cout << "Processing Behavior File: " << path << " END\n";
  }
  if (m_bhv_files.empty()) reportConfigWarning("no behavior files given (behaviors = file.bhv)");

  m_engine = std::make_unique<HelmEngine>(m_options, m_registry);
  m_engine->configure(file);
  for (const auto& line : m_engine->getConfigReport()) std::cout << line << "\n";
  for (const auto& problem : m_engine->getConfigProblems()) {
    std::cout << "  MALCONFIG: " << problem << "\n";
    reportConfigWarning(problem);
  }
  std::cout << "pHelmIvP is Running:\n";
  registerHelmVariables();
  return true;
}

bool HelmIvP::OnConnectToServer() {
  AppCastingMOOSApp::OnConnectToServer();
  m_registered.clear();
  registerHelmVariables();
  return true;
}

void HelmIvP::registerHelmVariables() {
  if (!m_engine) return;
  for (const auto& var : m_engine->getRegistrations()) {
    if (std::find(m_registered.begin(), m_registered.end(), var) != m_registered.end()) continue;
    Register(var, 0);
    m_registered.push_back(var);
  }
}

bool HelmIvP::OnNewMail(MOOSMSG_LIST& mail) {
  AppCastingMOOSApp::OnNewMail(mail);
  if (!m_engine) return true;
  const double now = MOOSTime();
  m_engine->setCurrTime(now - m_start_time);
  for (const auto& msg : mail) {
    if (m_ok_skew >= 0 && std::fabs(now - msg.GetTime()) > m_ok_skew) continue;
    const std::string& key = msg.GetKey();
    // Only another helm's heartbeat matters; this helm's own comes back as mail too.
    if (key == "IVPHELM_STATE" && msg.GetSource() == GetMOOSName()) continue;
    if (key == "HELM_VERBOSE") {
      const std::string mode = tolower(stripBlankEnds(msg.GetString()));
      if (mode == "verbose" || mode == "terse" || mode == "quiet") m_verbose = mode;
    }
    const double t = msg.GetTime() - m_start_time;
    if (msg.IsDouble()) {
      m_engine->handleMail(key, msg.GetDouble(), t);
    } else if (msg.IsString()) {
      m_engine->handleMail(key, msg.GetString(), t);
    }
  }
  return true;
}

bool HelmIvP::Iterate() {
  AppCastingMOOSApp::Iterate();
  if (m_engine) {
    const HelmIterationResult result = m_engine->iterate(m_curr_time - m_start_time, m_curr_time);
    for (const auto& post : result.posts) publish(post);
    // Behaviors may ask for new variables at any time (spawns, addInfoVars).
    registerHelmVariables();
    printIteration(result);
  }
  AppCastingMOOSApp::PostReport();
  return true;
}

void HelmIvP::publish(const VarDataPair& post) {
  if (post.is_string) {
    Notify(post.var, post.sval, post.aux);
  } else {
    Notify(post.var, post.dval, post.aux);
  }
}

void HelmIvP::printIteration(const HelmIterationResult& r) {
  if (m_verbose == "quiet") return;
  if (m_verbose == "terse") {
    // The appcast takes the terminal when it reports there; the heartbeat is for the rest.
    const char beat = r.state == HelmState::Disabled ? '!' : (r.decided ? '$' : '*');
    if (!GetTermReporting()) std::cout << beat << std::flush;
    return;
  }
  std::cout << "Iteration: " << r.iteration << " ****\nHelm Summary -----\n";
  for (const auto& b : r.behaviors) {
    if (b.produced) {
      std::cout << b.name << " produces obj-function - time:" << doubleToString(b.create_time, 2)
                << " pcs: " << doubleToString(b.pieces) << " pwt: " << doubleToString(b.pwt)
                << "\n";
    } else {
      std::cout << b.name << " did NOT produce an obj-function\n";
    }
  }
  int count = 0;
  for (const auto& b : r.behaviors) count += b.produced ? 1 : 0;
  std::cout << "Number of Objective Functions: " << count << "\n";
  for (const auto& [var, value] : r.decision)
    std::cout << "DESIRED_" << toupper(var) << ": " << doubleToString(value, 2) << "\n";
  std::cout << "(End) Iteration: " << r.iteration << " ****\n";
}

bool HelmIvP::buildReport() {
  if (!m_engine) return true;
  const bool malconfig = m_engine->getState() == HelmState::Malconfig;
  for (const auto& line : helmReportLines(m_engine->getStatus(), malconfig)) m_msgs << line << "\n";
  return true;
}
