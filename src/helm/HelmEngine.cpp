#include "HelmEngine.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>

#include "IvPDomainCodec.h"
#include "IvPFunctionCodec.h"
#include "IvPFunctionPackets.h"
#include "IvPProblem.h"
#include "MBUtils.h"
#include "MOOSTime.h"

// A live behavior. The library handle is declared first so it is released last.
struct HelmEngine::Slot {
  std::shared_ptr<const void> library;
  std::unique_ptr<IvPBehavior> bhv;
  bool failed = false;  // threw from a hook: never called again
  int pieces = 0;
  double create_time = 0;
  // The run state as of the last iteration and the helm's UTC time when it was entered.
  BehaviorState last_state = BehaviorState::Unset;
  double state_utc = 0;
};

// A `templating = clone|spawn` block: what a spawn request starts from.
struct HelmEngine::Template {
  std::string type;
  std::string name;
  std::string update_var;
  std::vector<BehaviorParam> params;
};

namespace {

// The reported loop, create and solve times; the stopwatch reads 0 in lock-step, where
// reports must repeat exactly from run to run (docs/lockstep.md).
double secondsSince(double start) { return MOOSStopwatchTime() - start; }

// Times are reported at 0.01 s, the resolution of the original's.
double centiseconds(double seconds) { return std::round(seconds * 100) / 100; }

std::string updatesText(const IvPBehavior& bhv) {
  if (bhv.getUpdateVar().empty()) return "n/a";
  return intToString(bhv.goodUpdates()) + "/" + intToString(bhv.badUpdates());
}

std::string joined(const std::vector<std::string>& names, const char* sep = ",") {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : sep) + n;
  return out;
}

// The per-state lists aloghelm and uHelmScope read, each with its count.
const char* const kGroupVars[] = {"IVPHELM_BHV_ACTIVE", "IVPHELM_BHV_RUNNING", "IVPHELM_BHV_IDLE"};

const char* const kOverrideVars[] = {"MOOS_MANUAL_OVERRIDE", "MOOS_MANUAL_OVERIDE"};

}  // namespace

HelmEngine::HelmEngine(HelmOptions options, const BehaviorRegistry& registry)
    : m_options(std::move(options)), m_registry(registry) {
  m_state = m_options.start_in_drive ? HelmState::Drive : HelmState::Park;
  if (m_options.standby > 0) m_state = HelmState::Standby;
  if (m_options.domain.size() == 0) m_problems.push_back("the helm has no decision domain");
  m_status.domain = m_options.domain;
  m_status.hold_on_apps = m_options.hold_on_apps;
  // These are posted when they change from empty, as the original's.
  for (const char* var : kGroupVars) m_last_helm_posts[var] = "";
  m_last_helm_posts["IVPHELM_STATEVARS"] = "";
  m_last_helm_posts["IVPHELM_UPDATEVARS"] = "";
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
  m_behaviors_ever = m_slots.size();
  for (const auto& t : m_templates) m_status.spawnable.push_back(t.name);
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
  // A spawn template is built only to prove it valid, and kept until onHelmStart (where
  // contact behaviors post their alert requests, guide 38.4); clones and plain blocks run.
  if (bhv.getTemplating() != "spawn")
    m_slots.push_back(std::move(slot));
  else
    m_template_slots.push_back(std::move(slot));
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
    const std::string state = stripBlankEnds(value);
    if (state == "MALCONFIG") return;
    m_other_state = state;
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
  if (m_state != HelmState::Malconfig) applyOverride();
  if (m_iterate_calls == 1) {
    postStartup(out);
  } else if (m_iterate_calls == 2 && m_options.standby <= 0) {
    // initialize_ waited one iteration for the MOOSDB to report a value first.
    postInitializations(out, true);
  }
  // The heartbeat opens the iteration's posts, as the original's.
  out.posts.push_back(VarDataPair::make("IVPHELM_STATE", getStateName()));
  if (m_state == HelmState::Drive) {
    driveIteration(out, utc_time);
  } else if (m_state == HelmState::Park) {
    parkIteration(out);
  }
  out.state = m_state;
  out.allstop = m_allstop;
  out.iteration = m_iteration;
  // Values received since this iteration began are kept for the next one.
  m_buffer.clearDeltaVectors();
  return out;
}

void HelmEngine::postStartup(HelmIterationResult& out) {
  // A standby helm leaves the community's variables as the primary set them.
  if (m_options.standby <= 0) postInitializations(out, false);
  postOnce(out, "IVPHELM_DOMAIN", getDomainSpec());
  if (!m_modes.empty()) postOnce(out, "IVPHELM_MODESET", m_modes.getModeSetSpec());
  for (const auto& f : m_bhv_files)
    out.posts.push_back(VarDataPair::make("PLOGGER_CMD", "COPY_FILE_REQUEST = " + f));
  for (const char* var : kGroupVars) postOnce(out, std::string(var) + "_CNT", 0.0);
  postOnce(out, "IVPHELM_BHV_DISABLED_CNT", 0.0);
  // What keeps the helm from driving, for whoever watches BHV_ERROR (uXMS, pMarineViewer).
  if (m_state == HelmState::Malconfig)
    for (const auto& problem : m_problems)
      out.posts.push_back(VarDataPair::make("BHV_ERROR", problem));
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
  // Another helm drives this vehicle: stop once (a helm in MALCONFIG never drove), saying
  // why as the original does, then fall silent for good.
  if (m_state != HelmState::Malconfig) {
    m_allstop = "DisabledByStandbyHelm";
    postAllStopReason(out);
    postAllStop(out);
  }
  out.posts.push_back(VarDataPair::make("IVPHELM_STATE", "DISABLED"));
  m_state = HelmState::Disabled;
  return true;
}

void HelmEngine::applyOverride() {
  if (!m_override_pending) return;
  m_override_pending = false;
  if (m_override_request == "false" && m_state == HelmState::Park) {
    m_state = HelmState::Drive;
    m_allstop.clear();
  } else if (m_override_request == "true" && m_state == HelmState::Drive && m_options.allow_park) {
    m_state = HelmState::Park;
    m_park_reason = "ManualOverride";
  }
}

void HelmEngine::parkIteration(HelmIterationResult& out) {
  // Entering PARK posts its reason and one zero to every decision variable.
  if (m_allstop == m_park_reason) return;
  m_allstop = m_park_reason;
  postAllStopReason(out);
  postAllStop(out);
}

void HelmEngine::driveIteration(HelmIterationResult& out, double utc_time) {
  ++m_iteration;
  const auto loop_start = MOOSStopwatchTime();
  if (!m_helm_started) startHelm(out);
  releaseHeldMessages(out);

  for (const auto& [var, value] : m_modes.evaluate(m_buffer)) {
    m_buffer.setValue(var, value);
    postOnce(out, var, value, "HELM_MODE");
  }
  spawnFromUpdates(out);
  postOnce(out, "IVPHELM_BHV_CNT", static_cast<double>(m_slots.size()));
  postOnce(out, "IVPHELM_BHV_CNT_EVER", static_cast<double>(m_behaviors_ever));
  out.posts.push_back(VarDataPair::make("IVPHELM_ITER", static_cast<double>(m_iteration)));

  // Each behavior's posts, then its function, in behavior order.
  std::vector<IvPFunction*> ipfs;
  std::vector<std::string> owners;
  double create_time = 0;
  int pieces = 0;
  for (auto& slot : m_slots) {
    if (slot->failed) continue;
    IvPFunction* ipf = runBehavior(*slot, out);
    noteStateChange(*slot, utc_time);
    create_time += slot->create_time;
    const std::string& name = slot->bhv->getDescriptor();
    out.behaviors.push_back(BehaviorOutcome{name, ipf != nullptr, slot->pieces,
                                            slot->bhv->getPriorityWt(), slot->create_time});
    collectMessages(*slot, out);
    if (!ipf) continue;
    for (auto& packet :
         IvPFunctionPackets(IvPFunctionToString(*ipf), name + "^" + uintToString(m_iteration))) {
      VarDataPair post = VarDataPair::make("BHV_IPF", packet);
      post.aux = name;
      out.posts.push_back(std::move(post));
    }
    ipfs.push_back(ipf);
    owners.push_back(name);
    pieces += ipf->size();
  }

  // Completed, non-perpetual behaviors die and free their names.
  for (auto it = m_slots.begin(); it != m_slots.end();) {
    IvPBehavior& bhv = *(*it)->bhv;
    if (!bhv.isComplete()) {
      ++it;
      continue;
    }
    const double now = m_buffer.getCurrTime();
    m_life_events.push_back(
        LifeEvent{now, m_iteration, bhv.getDescriptor(), bhv.getBehaviorType(), "death", ""});
    auto& done = m_status.completed;
    done.erase(std::remove_if(done.begin(), done.end(),
                              [&](const auto& b) { return b.name == bhv.getDescriptor(); }),
               done.end());
    done.push_back(BehaviorStatus{bhv.getDescriptor(), now, utc_time, 0, 0, updatesText(bhv)});
    it = m_slots.erase(it);
  }
  postOnce(out, "IVPHELM_STATEVARS", stateVars());
  for (const LifeEvent& e : m_life_events)
    out.posts.push_back(VarDataPair::make("IVPHELM_LIFE_EVENT", e.toString()));
  m_life_events.clear();

  double solve_time = 0;
  const std::string reason = solve(out, ipfs, owners, solve_time);
  for (IvPFunction* ipf : ipfs) delete ipf;
  const double loop_time = secondsSince(loop_start);

  updateStatus(out, utc_time, static_cast<int>(ipfs.size()), pieces, solve_time, create_time,
               loop_time, reason);
  out.posts.push_back(VarDataPair::make("IVPHELM_SUMMARY", m_summary.journal(m_status)));
  out.posts.push_back(VarDataPair::make("IVPHELM_IPF_CNT", static_cast<double>(ipfs.size())));
  out.posts.push_back(VarDataPair::make("IVPHELM_TOTAL_PCS_FORMED", static_cast<double>(pieces)));
  out.posts.push_back(VarDataPair::make("IVPHELM_TOTAL_PCS_CACHED", 0.0));
  postBehaviorGroups(out);
  setAllStop(reason, out);
  if (out.decided)
    for (const auto& [var, value] : m_status.decision)
      out.posts.push_back(VarDataPair::make(decisionVarName(var), value));
  out.posts.push_back(VarDataPair::make("IVPHELM_CREATE_CPU", m_status.create_time));
  out.posts.push_back(VarDataPair::make("IVPHELM_LOOP_CPU", m_status.loop_time));
  postOnce(out, "IVPHELM_UPDATEVARS", updateVars());
  // A behavior's post is observable by the behaviors on the next iteration (guide 6.2): at
  // high time warps one iteration is shorter than the DB's echo (a perpetual return
  // waypoint would otherwise complete twice before its DEPLOY = false came back).
  for (const VarDataPair& post : m_own_posts) {
    if (post.is_string)
      m_buffer.setValue(post.var, post.sval);
    else
      m_buffer.setValue(post.var, post.dval);
  }
  m_own_posts.clear();
  if (!out.decided && m_options.park_on_allstop) {
    m_state = HelmState::Park;
    m_park_reason = reason;
  }
}

void HelmEngine::noteStateChange(Slot& slot, double utc_time) {
  const BehaviorState state = slot.bhv->getRunState();
  if (state == slot.last_state) return;
  slot.last_state = state;
  slot.state_utc = utc_time;
}

void HelmEngine::startHelm(HelmIterationResult& out) {
  m_helm_started = true;
  for (auto& slot : m_slots) {
    IvPBehavior& bhv = *slot->bhv;
    m_life_events.push_back(LifeEvent{m_buffer.getCurrTime(), m_iteration, bhv.getDescriptor(),
                                      bhv.getBehaviorType(), "spawn", "helm_startup"});
    startBehavior(*slot, out, !m_options.hold_on_apps.empty());
  }
  for (auto& slot : m_template_slots) startBehavior(*slot, out, !m_options.hold_on_apps.empty());
  m_template_slots.clear();
}

void HelmEngine::startBehavior(Slot& slot, HelmIterationResult& out, bool hold) {
  IvPBehavior& bhv = *slot.bhv;
  try {
    bhv.onHelmStart();
  } catch (const std::exception& e) {
    failBehavior(slot, std::string("onHelmStart threw: ") + e.what(), out);
  } catch (...) {
    failBehavior(slot, "onHelmStart threw", out);
  }
  std::vector<VarDataPair> startup = bhv.takeMessages();
  for (auto& msg : startup) msg.aux = "HELM_STARTUP_MSG";
  bhv.postFlags("configflags");
  if (!hold) {
    // The configflags stay with the behavior's posts of its first run.
    for (auto& msg : startup) addPost(out, std::move(msg), bhv.getDescriptor());
    return;
  }
  for (auto& msg : bhv.takeMessages()) {
    msg.aux = uintToString(m_iteration) + ":" + bhv.getDescriptor();
    startup.push_back(std::move(msg));
  }
  for (auto& msg : startup) m_held.emplace_back(bhv.getDescriptor(), std::move(msg));
}

void HelmEngine::releaseHeldMessages(HelmIterationResult& out) {
  if (m_held.empty()) return;
  for (const auto& app : m_options.hold_on_apps)
    if (!m_apps_seen.count(app)) return;
  for (auto& [name, msg] : m_held) addPost(out, std::move(msg), name);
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
        if (tolower(param) == "name") {
          // A spawned name extends the template's (the original's Echo: bng-line- and
          // name=B0 give bng-line-B0); a name that already does is kept (guide 19.4).
          if (!value.empty() && !strBegins(value, tmpl.name)) value = tmpl.name + value;
          name = value;
        }
        params.push_back(BehaviorParam{param, value, SourceLine{tmpl.update_var, 0}});
      }
      const auto names = getBehaviorNames();
      if (name.empty() || std::find(names.begin(), names.end(), name) != names.end()) continue;
      std::string error;
      auto slot =
          makeBehavior(tmpl.type, params, SourceLine{"updates " + tmpl.update_var, 0}, error);
      const double now = m_buffer.getCurrTime();
      if (!slot) {
        m_life_events.push_back(LifeEvent{now, m_iteration, name, tmpl.type, "abort", update});
        continue;
      }
      IvPBehavior& bhv = *slot->bhv;
      bhv.ignoreUpdateOnce(update);
      bhv.setTemplateName(tmpl.name);
      m_life_events.push_back(
          LifeEvent{now, m_iteration, bhv.getDescriptor(), tmpl.type, "spawn", update});
      bhv.postFlags("spawnflags");
      startBehavior(*slot, out, false);
      auto& done = m_status.completed;
      done.erase(
          std::remove_if(done.begin(), done.end(), [&](const auto& b) { return b.name == name; }),
          done.end());
      m_slots.push_back(std::move(slot));
      ++m_behaviors_ever;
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
      const auto start = MOOSStopwatchTime();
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
        // The original's context: "<iteration>:<behavior>".
        ipf->setContextStr(uintToString(m_iteration) + ":" + bhv.getDescriptor());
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

std::string HelmEngine::solve(HelmIterationResult& out, const std::vector<IvPFunction*>& ipfs,
                              const std::vector<std::string>& owners, double& solve_time) {
  const bool error = std::any_of(m_slots.begin(), m_slots.end(),
                                 [](const auto& s) { return s->failed || !s->bhv->stateOK(); });
  if (error) return "BehaviorError";
  if (ipfs.empty()) return "NothingToDo";

  IvPProblem problem(m_options.domain);
  for (size_t i = 0; i < ipfs.size(); ++i) {
    if (!problem.addOF(ipfs[i])) {
      ++m_warnings;
      out.posts.push_back(VarDataPair::make(
          "BHV_WARNING", owners[i] + ": IvP function rejected: " + problem.getError()));
    }
  }
  problem.setSeed(m_last_decision);
  const auto start = MOOSStopwatchTime();
  const bool complete = problem.solve();
  solve_time = secondsSince(start);
  if (!complete) {
    // The original lists them last domain variable first (Delta: "speed,course" for a
    // course:speed:depth domain, the fixture log s4_delta).
    std::string missing;
    const auto vars = problem.getMissingVars();
    for (auto it = vars.rbegin(); it != vars.rend(); ++it)
      missing += (missing.empty() ? "" : ",") + *it;
    const std::string reason = missing.empty() ? "NothingToDo" : "MissingDecVars:" + missing;
    if (!missing.empty()) out.posts.push_back(VarDataPair::make("BHV_ERROR", reason));
    return reason;
  }
  m_last_decision.clear();
  for (unsigned int i = 0; i < m_options.domain.size(); ++i) {
    const std::string var = m_options.domain.getVarName(i);
    m_last_decision.push_back(problem.getResult(var));
    if (problem.hasDecision(var)) out.decision[var] = problem.getResult(var);
  }
  out.decided = true;
  return "clear";
}

void HelmEngine::updateStatus(const HelmIterationResult& out, double utc_time, int ofnum,
                              int pieces, double solve_time, double create_time, double loop_time,
                              const std::string& reason) {
  HelmStatus& s = m_status;
  s.iteration = m_iteration;
  s.time = m_buffer.getCurrTime();
  s.utc_time = utc_time;
  s.ofnum = ofnum;
  s.pieces_formed = pieces;
  s.warnings = m_warnings;
  s.solve_time = centiseconds(solve_time);
  s.create_time = centiseconds(create_time);
  s.loop_time = centiseconds(loop_time);
  s.max_solve_time = std::max(s.max_solve_time, s.solve_time);
  s.max_create_time = std::max(s.max_create_time, s.create_time);
  s.max_loop_time = std::max(s.max_loop_time, s.loop_time);
  s.total_create_time += s.create_time;
  s.halted = reason == "BehaviorError";
  s.halt_msg = s.halted ? reason : "";
  s.decided = out.decided;
  s.decision.clear();
  for (unsigned int i = 0; i < m_options.domain.size(); ++i) {
    auto it = out.decision.find(m_options.domain.getVarName(i));
    if (it != out.decision.end()) s.decision.emplace_back(it->first, it->second);
  }
  s.modes.clear();
  for (const auto& var : m_modes.getModeVars()) {
    bool ok = false;
    s.modes.emplace_back(var, m_buffer.sQuery(var, ok));
  }
  s.active.clear();
  s.running.clear();
  s.idle.clear();
  s.disabled.clear();
  for (const auto& slot : m_slots) {
    const IvPBehavior& bhv = *slot->bhv;
    BehaviorStatus b{bhv.getDescriptor(), bhv.getStateTimeEntered(),
                     slot->state_utc,     bhv.getPriorityWt(),
                     slot->pieces,        updatesText(bhv)};
    // A behavior that threw is never run again: the original's "disabled".
    if (slot->failed) {
      s.disabled.push_back(b);
    } else if (bhv.getRunState() == BehaviorState::Active) {
      s.active.push_back(b);
    } else if (bhv.getRunState() == BehaviorState::Running) {
      s.running.push_back(b);
    } else {
      s.idle.push_back(b);
    }
  }
}

void HelmEngine::postBehaviorGroups(HelmIterationResult& out) {
  const std::vector<BehaviorStatus>* groups[] = {&m_status.active, &m_status.running,
                                                 &m_status.idle};
  for (size_t g = 0; g < 3; ++g) {
    std::vector<std::string> names;
    for (const auto& b : *groups[g]) names.push_back(b.name);
    postOnce(out, kGroupVars[g], joined(names));
    postOnce(out, std::string(kGroupVars[g]) + "_CNT", static_cast<double>(names.size()));
  }
  postOnce(out, "IVPHELM_BHV_DISABLED_CNT", static_cast<double>(m_status.disabled.size()));
}

void HelmEngine::setAllStop(const std::string& reason, HelmIterationResult& out) {
  m_allstop = reason;
  postAllStopReason(out);
  if (reason != "clear") postAllStop(out);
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

void HelmEngine::collectMessages(Slot& slot, HelmIterationResult& out) {
  const std::string& name = slot.bhv->getDescriptor();
  for (auto& msg : slot.bhv->takeMessages()) {
    msg.aux = uintToString(m_iteration) + ":" + name;
    addPost(out, std::move(msg), name);
  }
}

void HelmEngine::addPost(HelmIterationResult& out, VarDataPair post, const std::string& behavior) {
  if (!m_filter.pass(behavior, post)) return;
  if (post.var == "BHV_WARNING") ++m_warnings;
  m_status.posts[post.var] =
      BehaviorPost{behavior, m_buffer.getCurrTime(), m_iteration, post.valueText()};
  m_own_posts.push_back(post);
  out.posts.push_back(std::move(post));
}

void HelmEngine::postInitializations(HelmIterationResult& out, bool deferred) {
  for (const auto& init : m_inits) {
    if (init.deferred != deferred) continue;
    if (deferred && m_buffer.isKnown(init.var)) continue;
    VarDataPair post;
    if (isNumber(init.value, false)) {
      post = VarDataPair::make(init.var, std::strtod(init.value.c_str(), nullptr));
      if (deferred) m_buffer.setValue(init.var, post.dval);
    } else {
      post = VarDataPair::make(init.var, stripQuotes(init.value));
      if (deferred) m_buffer.setValue(init.var, post.sval);
    }
    post.aux = "HELM_VAR_INIT";
    out.posts.push_back(std::move(post));
  }
}

void HelmEngine::postOnce(HelmIterationResult& out, const std::string& var,
                          const std::string& value, const std::string& aux) {
  auto it = m_last_helm_posts.find(var);
  if (it != m_last_helm_posts.end() && it->second == value) return;
  m_last_helm_posts[var] = value;
  VarDataPair post = VarDataPair::make(var, value);
  post.aux = aux;
  out.posts.push_back(std::move(post));
}

void HelmEngine::postOnce(HelmIterationResult& out, const std::string& var, double value) {
  const std::string text = doubleToStringX(value, 8);
  auto it = m_last_helm_posts.find(var);
  if (it != m_last_helm_posts.end() && it->second == text) return;
  m_last_helm_posts[var] = text;
  out.posts.push_back(VarDataPair::make(var, value));
}

std::string HelmEngine::stateVars() const {
  std::set<std::string> vars;
  for (const auto& slot : m_slots)
    for (const auto& v : slot->bhv->getStateVars()) vars.insert(v);
  return joined(std::vector<std::string>(vars.begin(), vars.end()));
}

std::string HelmEngine::updateVars() const {
  std::set<std::string> pairs;
  for (const auto& slot : m_slots)
    if (!slot->bhv->getUpdateVar().empty())
      pairs.insert(slot->bhv->getDescriptor() + "=" + slot->bhv->getUpdateVar());
  return joined(std::vector<std::string>(pairs.begin(), pairs.end()));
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
