// The behavior SDK: the superclass every helm behavior derives from (users guide ch. 7, 8,
// 13). Names and signatures follow the guide so its examples compile against it.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "InfoBuffer.h"
#include "IvPDomain.h"
#include "IvPFunction.h"
#include "LogicCondition.h"
#include "VarDataPair.h"

// Where a behavior stands in the current iteration (guide §6.5.3). Active is running plus
// an IvP function produced this iteration.
enum class BehaviorState { Unset, Idle, Running, Active, Complete };
std::string behaviorStateName(BehaviorState state);

class IvPBehavior {
 public:
  // `domain` is the helm's whole decision space; a behavior narrows m_domain to the
  // variables it decides on (subDomain()).
  explicit IvPBehavior(IvPDomain domain);
  virtual ~IvPBehavior() = default;
  IvPBehavior(const IvPBehavior&) = delete;
  IvPBehavior& operator=(const IvPBehavior&) = delete;

  // ---- Overloadable by behavior authors.
  // The superclass version handles the general parameters of guide §7.2 and returns false
  // for anything else; a subclass handles its own and returns false for what it does not
  // know or for a malformed value. The helm offers each pair to the superclass first.
  virtual bool setParam(std::string param, std::string value);
  // Called after a block of parameters (start-up or one update) has been applied.
  virtual void onSetParamComplete() {}
  // Called once when the helm first drives, after all behaviors exist.
  virtual void onHelmStart() {}
  // Running: return a new IvP function (the helm deletes it) or nullptr for none.
  virtual IvPFunction* onRunState() { return nullptr; }
  virtual void onIdleState() {}
  virtual void onCompleteState() {}
  virtual void onIdleToRunState() {}
  virtual void onRunToIdleState() {}
  // Expands $[MACRO]s in flag values. The superclass knows OWNSHIP, BHVNAME, BHVTYPE and
  // DUR_RUN_TIME (seconds on the duration clock); a behavior adds its own and calls this.
  virtual std::string expandMacros(std::string text) const;

  // ---- Invoked by the helm (not overloadable).
  // Applies this iteration's `updates` posts addressed to this behavior (guide §7.2.5).
  void checkUpdates();
  bool isComplete() const { return m_completed; }
  // Duration time-out, nostarve staleness, run conditions, and a usable domain.
  bool isRunnable();
  // flag_type: "runflags", "idleflags", "activeflags", "inactiveflags", "endflags",
  // "spawnflags", "configflags".
  void postFlags(const std::string& flag_type);

  // ---- Helm-side plumbing.
  void setInfoBuffer(const InfoBuffer* buffer) { m_info_buffer = buffer; }
  void setOwnshipName(const std::string& name) { m_us_name = name; }
  void setBehaviorType(const std::string& type) { m_behavior_type = type; }
  // Superclass setParam first, then the subclass's; records why when both refuse.
  bool applyParam(const std::string& param, const std::string& value);
  // An `updates` string applied verbatim at spawn time is not applied again by
  // checkUpdates() in the same iteration.
  void ignoreUpdateOnce(const std::string& update) { m_ignore_update = update; }
  // A behavior spawned from a template is named the template's name plus the name an update
  // gave; later updates address it by either (the original's avdcol_ + name=ben).
  void setTemplateName(const std::string& name) { m_template_name = name; }
  std::vector<VarDataPair> takeMessages();
  void setRunState(BehaviorState state, double time);
  BehaviorState getRunState() const { return m_state; }
  double getStateTimeEntered() const { return m_state_time; }

  const std::string& getDescriptor() const { return m_descriptor; }
  const std::string& getBehaviorType() const { return m_behavior_type; }
  const IvPDomain& getDomain() const { return m_domain; }
  double getPriorityWt() const { return m_priority_wt; }
  bool stateOK() const { return m_state_ok; }
  const std::string& getTemplating() const { return m_templating; }
  const std::string& getUpdateVar() const { return m_update_var; }
  bool isPerpetual() const { return m_perpetual; }
  // Every variable this behavior needs registered: info vars, condition, updates,
  // nostarve and duration_reset variables.
  std::vector<std::string> getInfoVars() const;
  // The variables of its conditions and of its run, idle, active, inactive and end flags
  // (what the helm lists in IVPHELM_STATEVARS).
  std::vector<std::string> getStateVars() const;
  const std::vector<LogicCondition>& getConditions() const { return m_conditions; }
  int goodUpdates() const { return m_good_updates; }
  int badUpdates() const { return m_bad_updates; }
  // Why the last applyParam() refused its pair, when the behavior said more than "no".
  const std::string& lastParamError() const { return m_param_error; }

 protected:
  // ---- Utilities for behavior authors (guide §7.5).
  void setComplete();
  // Comma-separated variable names the helm registers for on this behavior's behalf.
  // `type` is the original's optional tag ("no_warning"); registration does not depend on it.
  void addInfoVars(std::string var_names, std::string type = "");
  // Says why setParam() is about to refuse a pair; the helm adds it to the problem it
  // reports ("file:line: param = value (why)").
  void setParamError(std::string why) { m_param_error = std::move(why); }
  // Posts flags as the helm posts a flag type: macros expanded (a value that becomes a
  // number is posted as a double), and of several flags on one variable only the last.
  // For a behavior's own flag lists (the Waypoint's wptflag, cycleflag).
  void postFlagList(const std::vector<VarDataPair>& flags);

  std::string getBufferStringVal(std::string var, bool& ok) const;
  double getBufferDoubleVal(std::string var, bool& ok) const;
  double getBufferTimeVal(std::string var) const;
  double getBufferCurrTime() const;
  std::vector<std::string> getBufferStringVector(std::string var, bool& ok) const;
  std::vector<double> getBufferDoubleVector(std::string var, bool& ok) const;
  bool getBufferVarUpdated(std::string var) const { return getBufferTimeVal(var) == 0; }

  // Posts go out at the end of the iteration, through post_mapping and the helm's
  // duplication filter (key "repeatable" bypasses it).
  void postMessage(std::string var, std::string value, std::string key = "");
  void postMessage(std::string var, double value, std::string key = "");
  void postBoolMessage(std::string var, bool value, std::string key = "");
  void postIntMessage(std::string var, double value, std::string key = "");
  void postRepeatableMessage(std::string var, std::string value);
  void postRepeatableMessage(std::string var, double value);
  void postWMessage(std::string message);  // BHV_WARNING
  // BHV_ERROR; also marks the behavior failed, which puts the helm in all-stop.
  void postEMessage(std::string message);
  // Clears that mark, for a behavior an operator may reset after a breach (OpRegionV24's
  // `reset`): the helm drives again at its next iteration.
  void clearEMessageState() { m_state_ok = true; }

  IvPDomain m_domain;
  std::string m_descriptor;  // the behavior's name
  std::string m_us_name;     // ownship (community) name
  std::string m_behavior_type;
  double m_priority_wt = 100;
  const InfoBuffer* m_info_buffer = nullptr;

 private:
  void addMessage(VarDataPair pair);
  bool setFlag(const std::string& type, const std::string& value);
  bool durationTimedOut(double now);
  void postDurationStatus(double now);
  bool domainUsable() const;

  IvPDomain m_helm_domain;
  std::vector<LogicCondition> m_conditions;
  std::map<std::string, std::vector<VarDataPair>> m_flags;  // by flag type
  std::vector<std::string> m_info_vars;
  std::vector<VarDataPair> m_messages;
  std::map<std::string, std::string> m_post_mapping;
  std::string m_update_var;
  std::string m_ignore_update;
  std::string m_template_name;
  std::string m_templating = "disallowed";
  std::string m_param_error;
  int m_good_updates = 0;
  int m_bad_updates = 0;

  std::vector<std::string> m_nostarve_vars;
  double m_nostarve_secs = 0;

  double m_duration = -1;  // seconds, -1 = unlimited
  bool m_duration_idle_decay = true;
  bool m_duration_started = false;
  double m_duration_elapsed = 0;
  double m_duration_last_time = 0;
  std::string m_duration_status_var;
  std::optional<VarDataPair> m_duration_reset;

  bool m_perpetual = false;
  bool m_completed = false;
  bool m_state_ok = true;
  BehaviorState m_state = BehaviorState::Unset;
  double m_state_time = 0;
};

// The factory every behavior library exports (guide Listing 13.1):
//   extern "C" IvPBehavior* createBehavior(std::string name, IvPDomain domain);
using CreateBehaviorFn = IvPBehavior*(std::string, IvPDomain);
