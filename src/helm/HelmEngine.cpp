#include "HelmEngine.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <exception>

#include "IvPDomainCodec.h"
#include "IvPFunctionCodec.h"
#include "IvPProblem.h"
#include "MBUtils.h"

// A live behavior. The library handle is declared first so it is released last.
struct HelmEngine::Slot {
  std::shared_ptr<const void> library;
  std::unique_ptr<IvPBehavior> bhv;
  bool failed = false;  // threw from a hook: never called again
  int pieces = 0;
  double create_time = 0;
};

// A `templating = clone|spawn` block: what a spawn request starts from.
struct HelmEngine::Template {
  std::string type;
  std::string name;
  std::string update_var;
  std::vector<BehaviorParam> params;
};

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void addUnique(std::vector<std::string>& names, const std::string& name) {
  if (!name.empty() && std::find(names.begin(), names.end(), name) == names.end())
    names.push_back(name);
}

const char* const kOverrideVars[] = {"MOOS_MANUAL_OVERRIDE", "MOOS_MANUAL_OVERIDE"};

}  // namespace

HelmEngine::HelmEngine(HelmOptions options, const BehaviorRegistry& registry)
    : m_options(std::move(options)), m_registry(registry) {
  m_state = m_options.start_in_drive ? HelmState::Drive : HelmState::Park;
  if (m_options.standby > 0) m_state = HelmState::Standby;
  if (m_options.domain.size() == 0) m_problems.push_back("the helm has no decision domain");
}

HelmEngine::~HelmEngine() = default;

// ---------------------------------------------------------------- configuration

void HelmEngine::configure(const BehaviorFile& file) {
  for (const auto& p : file.problems) m_problems.push_back(p.describe());
  m_bhv_files = file.files;
  std::vector<FileProblem> mode_problems;
  m_modes.build(file.modes, mode_problems);
  for (const auto& p : mode_problems) m_problems.push_back(p.describe());
  m_inits = file.initializations;
  for (const auto& init : m_inits) {
    if (init.deferred) continue;
    if (isNumber(init.value, false)) {
      m_buffer.setValue(init.var, std::strtod(init.value.c_str(), nullptr));
    } else {
      m_buffer.setValue(init.var, stripQuotes(init.value));
    }
  }
  for (const auto& spec : file.behaviors) buildBehavior(spec);
  checkNames();
  if (!m_problems.empty()) m_state = HelmState::Malconfig;
}

std::unique_ptr<HelmEngine::Slot> HelmEngine::makeBehavior(const std::string& type,
                                                           const std::vector<BehaviorParam>& params,
                                                           const SourceLine& at,
                                                           std::string& error) {
  CreatedBehavior created = m_registry.create(type, m_options.domain);
  if (!created.behavior) {
    error = at.where() + ": " + created.error;
    return nullptr;
  }
  auto slot = std::make_unique<Slot>();
  slot->library = std::move(created.library);
  slot->bhv = std::move(created.behavior);
  IvPBehavior& bhv = *slot->bhv;
  bhv.setInfoBuffer(&m_buffer);
  bhv.setOwnshipName(m_options.ownship);
  try {
    for (const auto& p : params) {
      if (bhv.applyParam(p.param, p.value)) continue;
      error = p.at.where() + ": " + p.param + " = " + p.value;
      if (!bhv.lastParamError().empty()) error += " (" + bhv.lastParamError() + ")";
      return nullptr;
    }
    bhv.onSetParamComplete();
  } catch (const std::exception& e) {
    error = at.where() + ": " + type + " threw while configured: " + e.what();
    return nullptr;
  } catch (...) {
    error = at.where() + ": " + type + " threw while configured";
    return nullptr;
  }
  if (bhv.getDescriptor().empty()) {
    error = at.where() + ": behavior of type " + type + " has no name";
    return nullptr;
  }
  return slot;
}

void HelmEngine::buildBehavior(const BehaviorSpec& spec) {
  std::string error;
  auto slot = makeBehavior(spec.type, spec.params, spec.at, error);
  if (!slot) {
    m_problems.push_back(error);
    return;
  }
  const std::string origin = m_registry.origin(spec.type);
  m_config_report.push_back(std::string("    InitializeBehavior: found ") +
                            (origin == "static" ? "static" : "dynamic") + " behavior " + spec.type);
  IvPBehavior& bhv = *slot->bhv;
  if (bhv.getTemplating() != "disallowed") {
    m_templates.push_back(
        Template{spec.type, bhv.getDescriptor(), bhv.getUpdateVar(), spec.params});
  }
  // A spawn template is built only to prove it valid; clones and plain blocks run.
  if (bhv.getTemplating() != "spawn") m_slots.push_back(std::move(slot));
}

void HelmEngine::checkNames() {
  std::vector<std::string> names;
  for (const auto& s : m_slots) names.push_back(s->bhv->getDescriptor());
  for (const auto& t : m_templates)
    if (std::none_of(names.begin(), names.end(), [&](auto& n) { return n == t.name; }))
      names.push_back(t.name);
  for (size_t i = 0; i < names.size(); ++i) {
    for (size_t j = i + 1; j < names.size(); ++j) {
      if (names[i] == names[j]) {
        m_problems.push_back("Duplicate behavior name found: " + names[i]);
      } else if (strBegins(names[j], names[i]) || strBegins(names[i], names[j])) {
        // Spawned names extend their template's name, so no name may prefix another.
        m_problems.push_back("Behavior name " + names[i] + " and " + names[j] +
                             ": one is a prefix of the other");
      }
    }
  }
}

// ---------------------------------------------------------------- mail

void HelmEngine::handleMail(const std::string& var, const std::string& value, double msg_time) {
  if (m_state == HelmState::Disabled) return;
  m_buffer.setValue(var, value);
  noteMail(var, value, msg_time);
}

void HelmEngine::handleMail(const std::string& var, double value, double msg_time) {
  if (m_state == HelmState::Disabled) return;
  m_buffer.setValue(var, value);
  noteMail(var, doubleToStringX(value), msg_time);
}

void HelmEngine::noteMail(const std::string& var, const std::string& value, double msg_time) {
  const bool is_override =
      std::find(std::begin(kOverrideVars), std::end(kOverrideVars), var) !=
          std::end(kOverrideVars) ||
      std::find(m_options.other_override_vars.begin(), m_options.other_override_vars.end(), var) !=
          m_options.other_override_vars.end();
  if (is_override) {
    const double t = msg_time < 0 ? m_buffer.getCurrTime() : msg_time;
    const std::string v = tolower(stripBlankEnds(value));
    if ((v == "true" || v == "false") && t >= m_override_time) {
      m_override_request = v;
      m_override_time = t;
      m_override_pending = true;
    }
  } else if (var == "DB_CLIENTS") {
    for (const auto& app : parseString(value, ','))
      if (!stripBlankEnds(app).empty()) m_apps_seen.insert(stripBlankEnds(app));
  } else if (var == "IVPHELM_STATE") {
    m_other_state = stripBlankEnds(value);
    m_other_time = m_buffer.getCurrTime();
  } else if (var == "HELM_MAP_CLEAR") {
    m_filter.clear();
  } else if (var == "IVPHELM_REJOURNAL") {
    m_summary.requestFull();
  }
}

std::vector<std::string> HelmEngine::getRegistrations() const {
  std::vector<std::string> vars(std::begin(kOverrideVars), std::end(kOverrideVars));
  for (const auto& v : m_options.other_override_vars) addUnique(vars, v);
  for (const char* v : {"HELM_MAP_CLEAR", "HELM_VERBOSE", "IVPHELM_REJOURNAL", "IVPHELM_STATE"})
    addUnique(vars, v);
  for (const auto& v : m_modes.getConditionVars()) addUnique(vars, v);
  for (const auto& s : m_slots)
    for (const auto& v : s->bhv->getInfoVars()) addUnique(vars, v);
  for (const auto& t : m_templates) addUnique(vars, t.update_var);
  if (!m_options.hold_on_apps.empty()) addUnique(vars, "DB_CLIENTS");
  for (const auto& init : m_inits)
    if (init.deferred) addUnique(vars, init.var);
  // The helm computes mode variables itself; mail on them would only confuse it.
  const auto mode_vars = m_modes.getModeVars();
  vars.erase(std::remove_if(vars.begin(), vars.end(),
                            [&](const std::string& v) {
                              return std::find(mode_vars.begin(), mode_vars.end(), v) !=
                                     mode_vars.end();
                            }),
             vars.end());
  return vars;
}

// ---------------------------------------------------------------- iteration

HelmIterationResult HelmEngine::iterate(double t, double utc_time) {
  HelmIterationResult out;
  m_buffer.setCurrTime(t);
  ++m_iterate_calls;
  out.state = m_state;
  if (m_state == HelmState::Disabled) return out;
  if (standbyIteration(out) || checkDisabled(out)) {
    out.state = m_state;
    m_buffer.clearDeltaVectors();
    return out;
  }
  if (m_state != HelmState::Malconfig) applyOverride(out);

  if (m_state == HelmState::Drive) {
    driveIteration(out, utc_time);
  } else if (m_state == HelmState::Park && m_override_request == "true") {
    m_allstop = "ManualOverride";
    postAllStopReason(out);
  }
  if (m_iterate_calls == 1) {
    // A standby helm leaves the community's variables as the primary set them.
    if (m_options.standby <= 0) postInitializations(out, false);
    postOnce(out, "IVPHELM_DOMAIN", getDomainSpec());
    if (!m_modes.empty()) postOnce(out, "IVPHELM_MODESET", m_modes.getModeSetSpec());
    for (const auto& f : m_bhv_files)
      out.posts.push_back(VarDataPair::make("PLOGGER_CMD", "COPY_FILE_REQUEST = " + f));
  } else if (m_iterate_calls == 2 && m_options.standby <= 0) {
    // initialize_ waited one iteration for the MOOSDB to report a value first.
    postInitializations(out, true);
  }
  out.posts.push_back(VarDataPair::make("IVPHELM_STATE", getStateName()));
  out.state = m_state;
  out.allstop = m_allstop;
  out.iteration = m_iteration;
  // Values received since this iteration began are kept for the next one.
  m_buffer.clearDeltaVectors();
  return out;
}

bool HelmEngine::standbyIteration(HelmIterationResult& out) {
  if (m_state != HelmState::Standby) return false;
  const double now = m_buffer.getCurrTime();
  // Until a heartbeat arrives, the gap is counted from the standby helm's own start.
  if (m_other_state.empty() && m_other_time == 0) m_other_time = now;
  if (now - m_other_time <= m_options.standby) {
    if (m_iterate_calls == 1) postOnce(out, "IVPHELM_DOMAIN", getDomainSpec());
    out.posts.push_back(VarDataPair::make("IVPHELM_STATE", "STANDBY"));
    return true;
  }
  // Take-over is for good; the primary's later heartbeats are ignored (checkDisabled).
  m_took_over = true;
  m_state = m_override_request == "true" ? HelmState::Park : HelmState::Drive;
  m_override_pending = false;
  return false;
}

bool HelmEngine::checkDisabled(HelmIterationResult& out) {
  if (m_took_over || m_options.standby > 0 || m_other_state.empty() || m_other_state == "STANDBY" ||
      m_other_state == "DISABLED")
    return false;
  // Another helm drives this vehicle: stop once, then fall silent for good.
  postAllStop(out);
  out.posts.push_back(VarDataPair::make("IVPHELM_STATE", "DISABLED"));
  m_state = HelmState::Disabled;
  return true;
}

void HelmEngine::applyOverride(HelmIterationResult& out) {
  if (!m_override_pending) return;
  m_override_pending = false;
  if (m_override_request == "false" && m_state == HelmState::Park) {
    m_state = HelmState::Drive;
    m_allstop.clear();
  } else if (m_override_request == "true" && m_state == HelmState::Drive && m_options.allow_park) {
    // Going to PARK posts one last zero to every decision variable.
    postAllStop(out);
    m_state = HelmState::Park;
  }
}

void HelmEngine::driveIteration(HelmIterationResult& out, double utc_time) {
  ++m_iteration;
  const auto loop_start = Clock::now();
  if (!m_helm_started) startHelm(out);
  releaseHeldMessages(out);

  for (const auto& [var, value] : m_modes.evaluate(m_buffer)) {
    m_buffer.setValue(var, value);
    postOnce(out, var, value);
  }
  spawnFromUpdates(out);

  std::vector<IvPFunction*> ipfs;
  double create_time = 0;
  for (auto& slot : m_slots) {
    if (slot->failed) continue;
    IvPFunction* ipf = runBehavior(*slot, out);
    create_time += slot->create_time;
    BehaviorOutcome outcome{slot->bhv->getDescriptor(), ipf != nullptr, slot->pieces,
                            slot->bhv->getPriorityWt(), slot->create_time};
    out.behaviors.push_back(outcome);
    if (ipf) ipfs.push_back(ipf);
  }

  double solve_time = 0;
  postDecisions(out, ipfs, solve_time);
  for (IvPFunction* ipf : ipfs) {
    out.posts.push_back(VarDataPair::make("BHV_IPF", IvPFunctionToString(*ipf)));
    delete ipf;
  }
  collectMessages(out);

  // Completed, non-perpetual behaviors die and free their names.
  for (auto it = m_slots.begin(); it != m_slots.end();) {
    IvPBehavior& bhv = *(*it)->bhv;
    if (!bhv.isComplete()) {
      ++it;
      continue;
    }
    postLifeEvent(out, LifeEvent{m_buffer.getCurrTime(), m_iteration, bhv.getDescriptor(),
                                 bhv.getBehaviorType(), "death", ""});
    addUnique(m_completed, bhv.getDescriptor());
    it = m_slots.erase(it);
  }

  const double loop_time = secondsSince(loop_start);
  out.posts.push_back(VarDataPair::make("HELM_IPF_COUNT", static_cast<double>(ipfs.size())));
  out.posts.push_back(VarDataPair::make("CREATE_CPU", create_time));
  out.posts.push_back(VarDataPair::make("LOOP_CPU", loop_time));

  std::vector<std::pair<std::string, std::string>> summary = {
      {"iter", uintToString(m_iteration)},
      {"ofnum", intToString(static_cast<long long>(ipfs.size()))},
      {"warnings", intToString(m_warnings)},
      {"utc_time", doubleToString(utc_time, 2)},
      {"solve_time", doubleToString(solve_time, 2)},
      {"create_time", doubleToString(create_time, 2)},
      {"loop_time", doubleToString(loop_time, 2)}};
  for (const auto& [var, value] : out.decision)
    summary.emplace_back("var", var + ":" + doubleToStringX(value, 4));
  summary.emplace_back("halted", out.decided ? "false" : "true");
  summary.emplace_back("running_bhvs", summaryList(BehaviorState::Running));
  summary.emplace_back("active_bhvs", summaryList(BehaviorState::Active));
  std::string modes;
  for (const auto& var : m_modes.getModeVars()) {
    bool ok = false;
    if (!modes.empty()) modes += "$";
    modes += var + "@" + m_buffer.sQuery(var, ok);
  }
  if (!modes.empty()) summary.emplace_back("modes", modes);
  summary.emplace_back("idle_bhvs", summaryList(BehaviorState::Idle));
  std::string completed;
  for (const auto& name : m_completed) completed += (completed.empty() ? "" : ":") + name;
  summary.emplace_back("completed_bhvs", completed.empty() ? "none" : completed);
  out.posts.push_back(VarDataPair::make("IVPHELM_SUMMARY", m_summary.journal(summary)));

  // Per-state behavior lists and the mode, posted on change, as aloghelm reads them.
  out.posts.push_back(VarDataPair::make("IVPHELM_ITER", static_cast<double>(m_iteration)));
  const std::pair<const char*, BehaviorState> groups[] = {
      {"IVPHELM_BHV_ACTIVE", BehaviorState::Active},
      {"IVPHELM_BHV_RUNNING", BehaviorState::Running},
      {"IVPHELM_BHV_IDLE", BehaviorState::Idle}};
  for (const auto& [var, state] : groups) {
    std::string names;
    for (const auto& slot : m_slots)
      if (slot->bhv->getRunState() == state && !slot->failed)
        names += (names.empty() ? "" : ",") + slot->bhv->getDescriptor();
    postOnce(out, var, names);
  }
  std::string done;
  for (const auto& name : m_completed) done += (done.empty() ? "" : ",") + name;
  postOnce(out, "IVPHELM_BHV_COMPLETED", done);
  const auto mode_vars = m_modes.getModeVars();
  if (!mode_vars.empty()) {
    bool ok = false;
    postOnce(out, "IVPHELM_MODE", m_buffer.sQuery(mode_vars.front(), ok));
  }

  std::string statevars;
  for (const auto& v : getRegistrations()) {
    if (v.rfind("MOOS_MANUAL", 0) == 0 || v == "HELM_MAP_CLEAR" || v == "HELM_VERBOSE" ||
        v == "IVPHELM_REJOURNAL" || v == "IVPHELM_STATE" || v == "DB_CLIENTS")
      continue;
    statevars += (statevars.empty() ? "" : ",") + v;
  }
  postOnce(out, "IVPHELM_STATEVARS", statevars);
  if (!out.decided && m_options.park_on_allstop) m_state = HelmState::Park;
}

void HelmEngine::startHelm(HelmIterationResult& out) {
  m_helm_started = true;
  for (auto& slot : m_slots) {
    IvPBehavior& bhv = *slot->bhv;
    postLifeEvent(out, LifeEvent{m_buffer.getCurrTime(), m_iteration, bhv.getDescriptor(),
                                 bhv.getBehaviorType(), "spawn", "helm startup"});
    try {
      bhv.postFlags("configflags");
      bhv.onHelmStart();
    } catch (const std::exception& e) {
      failBehavior(*slot, std::string("onHelmStart threw: ") + e.what(), out);
    } catch (...) {
      failBehavior(*slot, "onHelmStart threw", out);
    }
  }
  if (!m_options.hold_on_apps.empty()) holdStartupMessages();
}

void HelmEngine::holdStartupMessages() {
  for (auto& slot : m_slots)
    for (auto& msg : slot->bhv->takeMessages())
      m_held.emplace_back(slot->bhv->getDescriptor(), std::move(msg));
}

void HelmEngine::releaseHeldMessages(HelmIterationResult& out) {
  if (m_held.empty()) return;
  for (const auto& app : m_options.hold_on_apps)
    if (!m_apps_seen.count(app)) return;
  for (auto& [name, msg] : m_held)
    if (m_filter.pass(name, msg)) out.posts.push_back(std::move(msg));
  m_held.clear();
}

void HelmEngine::spawnFromUpdates(HelmIterationResult& out) {
  for (const auto& tmpl : m_templates) {
    if (tmpl.update_var.empty()) continue;
    bool ok = false;
    for (const auto& update : m_buffer.sQueryDeltas(tmpl.update_var, ok)) {
      std::string name;
      std::vector<BehaviorParam> params = tmpl.params;
      for (const auto& part : parseString(update, '#')) {
        std::string value = part;
        const std::string param = biteStringX(value, '=');
        if (param.empty()) continue;
        if (tolower(param) == "name") name = value;
        params.push_back(BehaviorParam{param, value, SourceLine{tmpl.update_var, 0}});
      }
      const auto names = getBehaviorNames();
      if (name.empty() || std::find(names.begin(), names.end(), name) != names.end()) continue;
      std::string error;
      auto slot =
          makeBehavior(tmpl.type, params, SourceLine{"updates " + tmpl.update_var, 0}, error);
      if (!slot) {
        postLifeEvent(
            out, LifeEvent{m_buffer.getCurrTime(), m_iteration, "", tmpl.type, "abort", update});
        continue;
      }
      IvPBehavior& bhv = *slot->bhv;
      bhv.ignoreUpdateOnce(update);
      postLifeEvent(out, LifeEvent{m_buffer.getCurrTime(), m_iteration, bhv.getDescriptor(),
                                   tmpl.type, "spawn", update});
      try {
        bhv.postFlags("spawnflags");
        bhv.postFlags("configflags");
        bhv.onHelmStart();
      } catch (...) {
        failBehavior(*slot, "onHelmStart threw", out);
      }
      m_completed.erase(std::remove(m_completed.begin(), m_completed.end(), name),
                        m_completed.end());
      m_slots.push_back(std::move(slot));
    }
  }
}

IvPFunction* HelmEngine::runBehavior(Slot& slot, HelmIterationResult& out) {
  IvPBehavior& bhv = *slot.bhv;
  const double now = m_buffer.getCurrTime();
  slot.pieces = 0;
  slot.create_time = 0;
  IvPFunction* ipf = nullptr;
  try {
    bhv.checkUpdates();
    if (bhv.isComplete()) return nullptr;
    const bool runnable = bhv.isRunnable();
    if (bhv.isComplete()) {
      bhv.setRunState(BehaviorState::Complete, now);
      return nullptr;
    }
    const BehaviorState prev = bhv.getRunState();
    const bool was_running = prev == BehaviorState::Running || prev == BehaviorState::Active;
    if (runnable) {
      if (!was_running) {
        if (prev == BehaviorState::Idle) bhv.onIdleToRunState();
        bhv.postFlags("runflags");
      }
      const auto start = Clock::now();
      ipf = bhv.onRunState();
      slot.create_time = secondsSince(start);
      if (ipf && ipf->size() == 0) {
        delete ipf;
        ipf = nullptr;
      }
      if (ipf) {
        if (prev != BehaviorState::Active) bhv.postFlags("activeflags");
        bhv.setRunState(BehaviorState::Active, now);
        ipf->setPWT(bhv.getPriorityWt());
        ipf->setContextStr(bhv.getDescriptor());
        slot.pieces = ipf->size();
      } else {
        if (prev == BehaviorState::Active) bhv.postFlags("inactiveflags");
        bhv.setRunState(BehaviorState::Running, now);
      }
    } else {
      if (was_running) bhv.onRunToIdleState();
      if (prev != BehaviorState::Idle) bhv.postFlags("idleflags");
      if (prev == BehaviorState::Active) bhv.postFlags("inactiveflags");
      bhv.setRunState(BehaviorState::Idle, now);
      bhv.onIdleState();
    }
    if (bhv.isComplete()) bhv.setRunState(BehaviorState::Complete, now);
  } catch (const std::exception& e) {
    delete ipf;
    failBehavior(slot, std::string("threw: ") + e.what(), out);
    return nullptr;
  } catch (...) {
    delete ipf;
    failBehavior(slot, "threw an unknown exception", out);
    return nullptr;
  }
  return ipf;
}

void HelmEngine::failBehavior(Slot& slot, const std::string& what, HelmIterationResult& out) {
  slot.failed = true;
  out.posts.push_back(VarDataPair::make("BHV_ERROR", slot.bhv->getDescriptor() + " " + what));
}

void HelmEngine::postDecisions(HelmIterationResult& out, const std::vector<IvPFunction*>& ipfs,
                               double& solve_time) {
  const bool error = std::any_of(m_slots.begin(), m_slots.end(),
                                 [](const auto& s) { return s->failed || !s->bhv->stateOK(); });
  if (error) return setAllStop("BehaviorError", out);
  if (ipfs.empty()) return setAllStop("NothingToDo", out);

  IvPProblem problem(m_options.domain);
  for (IvPFunction* ipf : ipfs) {
    if (!problem.addOF(ipf)) {
      ++m_warnings;
      out.posts.push_back(VarDataPair::make(
          "BHV_WARNING", ipf->getContextStr() + ": IvP function rejected: " + problem.getError()));
    }
  }
  problem.setSeed(m_last_decision);
  const auto start = Clock::now();
  const bool complete = problem.solve();
  solve_time = secondsSince(start);
  if (!complete) {
    std::string missing;
    for (const auto& var : problem.getMissingVars()) missing += (missing.empty() ? "" : ",") + var;
    const std::string reason = missing.empty() ? "NothingToDo" : "MissingDecVars:" + missing;
    if (!missing.empty()) out.posts.push_back(VarDataPair::make("BHV_ERROR", reason));
    return setAllStop(reason, out);
  }
  m_last_decision.clear();
  for (unsigned int i = 0; i < m_options.domain.size(); ++i) {
    const std::string var = m_options.domain.getVarName(i);
    m_last_decision.push_back(problem.getResult(var));
    if (!problem.hasDecision(var)) continue;
    out.decision[var] = problem.getResult(var);
    out.posts.push_back(VarDataPair::make(decisionVarName(var), problem.getResult(var)));
  }
  out.decided = true;
  setAllStop("clear", out);
}

void HelmEngine::setAllStop(const std::string& reason, HelmIterationResult& out) {
  m_allstop = reason;
  if (reason != "clear") postAllStop(out);
  postAllStopReason(out);
}

void HelmEngine::postAllStopReason(HelmIterationResult& out) {
  if (m_allstop == m_last_allstop_posted) return;
  out.posts.push_back(VarDataPair::make("IVPHELM_ALLSTOP", m_allstop));
  m_last_allstop_posted = m_allstop;
}

void HelmEngine::postAllStop(HelmIterationResult& out) {
  for (unsigned int i = 0; i < m_options.domain.size(); ++i)
    out.posts.push_back(VarDataPair::make(decisionVarName(m_options.domain.getVarName(i)), 0.0));
}

void HelmEngine::collectMessages(HelmIterationResult& out) {
  for (auto& slot : m_slots) {
    const std::string& name = slot->bhv->getDescriptor();
    for (auto& msg : slot->bhv->takeMessages()) {
      if (!m_filter.pass(name, msg)) continue;
      if (msg.var == "BHV_WARNING") ++m_warnings;
      out.posts.push_back(std::move(msg));
    }
  }
}

void HelmEngine::postInitializations(HelmIterationResult& out, bool deferred) {
  for (const auto& init : m_inits) {
    if (init.deferred != deferred) continue;
    if (deferred && m_buffer.isKnown(init.var)) continue;
    if (isNumber(init.value, false)) {
      const double v = std::strtod(init.value.c_str(), nullptr);
      if (deferred) m_buffer.setValue(init.var, v);
      out.posts.push_back(VarDataPair::make(init.var, v));
    } else {
      const std::string v = stripQuotes(init.value);
      if (deferred) m_buffer.setValue(init.var, v);
      out.posts.push_back(VarDataPair::make(init.var, v));
    }
  }
}

void HelmEngine::postOnce(HelmIterationResult& out, const std::string& var,
                          const std::string& value) {
  auto it = m_last_helm_posts.find(var);
  if (it != m_last_helm_posts.end() && it->second == value) return;
  m_last_helm_posts[var] = value;
  out.posts.push_back(VarDataPair::make(var, value));
}

void HelmEngine::postLifeEvent(HelmIterationResult& out, const LifeEvent& event) {
  out.posts.push_back(VarDataPair::make("IVPHELM_LIFE_EVENT", event.toString()));
}

std::string HelmEngine::summaryList(BehaviorState state) const {
  std::string list;
  const double now = m_buffer.getCurrTime();
  for (const auto& slot : m_slots) {
    const IvPBehavior& bhv = *slot->bhv;
    if (bhv.getRunState() != state || slot->failed) continue;
    std::string entry =
        bhv.getDescriptor() + "$" + doubleToString(now - bhv.getStateTimeEntered(), 1);
    if (state == BehaviorState::Active) {
      entry += "$" + doubleToString(bhv.getPriorityWt(), 2) + "$" + intToString(slot->pieces) +
               "$" + doubleToString(slot->create_time, 2) + "$" + intToString(bhv.goodUpdates()) +
               "/" + intToString(bhv.badUpdates());
    } else {
      entry += "$n/a";
    }
    list += (list.empty() ? "" : ":") + entry;
  }
  return list.empty() ? "none" : list;
}

std::string HelmEngine::decisionVarName(const std::string& domain_var) const {
  // The guide's one renaming: the course variable is posted as DESIRED_HEADING.
  const std::string name = tolower(domain_var) == "course" ? "HEADING" : toupper(domain_var);
  return (m_options.helm_prefix.empty() ? "" : m_options.helm_prefix + "_") + "DESIRED_" + name;
}

std::vector<std::string> HelmEngine::getBehaviorNames() const {
  std::vector<std::string> names;
  for (const auto& s : m_slots) names.push_back(s->bhv->getDescriptor());
  return names;
}

std::string HelmEngine::getDomainSpec() const { return IvPDomainToString(m_options.domain); }
