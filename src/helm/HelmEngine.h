// The helm without sockets: mail in, one iteration, posts out (guide ch. 5-7). pHelmIvP
// feeds it MOOS mail and publishes what it returns; tests drive it directly.
#pragma once

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "BehaviorFile.h"
#include "BehaviorRegistry.h"
#include "DuplicationFilter.h"
#include "HelmOptions.h"
#include "HelmState.h"
#include "HelmStatus.h"
#include "HelmSummary.h"
#include "InfoBuffer.h"
#include "LifeEvent.h"
#include "ModeSet.h"
#include "VarDataPair.h"

// What one behavior did in an iteration, for the verbose terminal report.
struct BehaviorOutcome {
  std::string name;
  bool produced = false;
  int pieces = 0;
  double pwt = 0;
  double create_time = 0;
};

struct HelmIterationResult {
  std::vector<VarDataPair> posts;  // in posting order
  HelmState state = HelmState::Park;
  bool decided = false;                    // DESIRED_* from a solve (not all-stop, not parked)
  std::string allstop;                     // "clear" or the reason
  std::map<std::string, double> decision;  // domain variable -> value when decided
  std::vector<BehaviorOutcome> behaviors;
  unsigned long iteration = 0;
};

class HelmEngine {
 public:
  HelmEngine(HelmOptions options, const BehaviorRegistry& registry);
  ~HelmEngine();
  HelmEngine(const HelmEngine&) = delete;
  HelmEngine& operator=(const HelmEngine&) = delete;

  // Builds behaviors, modes and initializations. Any problem (file syntax, unknown type,
  // bad parameter, duplicate or prefix names, bad domain) leaves the helm in MALCONFIG,
  // with each problem in getConfigProblems(); it then never drives.
  void configure(const BehaviorFile& file);
  const std::vector<std::string>& getConfigProblems() const { return m_problems; }
  // One "InitializeBehavior: ..." line per behavior built, for the start-up banner.
  const std::vector<std::string>& getConfigReport() const { return m_config_report; }

  // Mail on IVPHELM_STATE is taken as another helm's heartbeat (the caller drops the
  // helm's own posts), except MALCONFIG: a helm that cannot drive holds no standby back.
  // Helm-local time in seconds since launch; mail is stamped with it.
  void setCurrTime(double t) { m_buffer.setCurrTime(t); }
  void handleMail(const std::string& var, const std::string& value, double msg_time = -1);
  void handleMail(const std::string& var, double value, double msg_time = -1);

  // One helm iteration at local time `t`; utc_time only appears in the summary.
  HelmIterationResult iterate(double t, double utc_time = 0);

  // Variables the helm needs from the MOOSDB (it grows as behaviors spawn or ask).
  std::vector<std::string> getRegistrations() const;

  HelmState getState() const { return m_state; }
  std::string getStateName() const { return helmStateName(m_state, m_took_over); }
  const InfoBuffer& getInfoBuffer() const { return m_buffer; }
  std::vector<std::string> getBehaviorNames() const;
  unsigned long getIteration() const { return m_iteration; }
  std::string getDomainSpec() const;
  // The summary and appcast content as of the last DRIVE iteration.
  const HelmStatus& getStatus() const { return m_status; }

 private:
  struct Slot;
  struct Template;

  void buildBehavior(const BehaviorSpec& spec);
  std::unique_ptr<Slot> makeBehavior(const std::string& type,
                                     const std::vector<BehaviorParam>& params, const SourceLine& at,
                                     std::string& error);
  void checkNames();
  void postStartup(HelmIterationResult& out);
  void driveIteration(HelmIterationResult& out, double utc_time);
  void parkIteration(HelmIterationResult& out);
  void startHelm(HelmIterationResult& out);
  // onHelmStart() and the start-up flags of one behavior; `hold` keeps their posts for
  // hold_on_app.
  void startBehavior(Slot& slot, HelmIterationResult& out, bool hold);
  void spawnFromUpdates(HelmIterationResult& out);
  IvPFunction* runBehavior(Slot& slot, HelmIterationResult& out);
  void noteStateChange(Slot& slot, double utc_time);
  void failBehavior(Slot& slot, const std::string& what, HelmIterationResult& out);
  // Solves this iteration's functions into out.decision; returns the all-stop reason
  // ("clear" when decided).
  std::string solve(HelmIterationResult& out, const std::vector<IvPFunction*>& ipfs,
                    const std::vector<std::string>& owners, double& solve_time);
  void updateStatus(const HelmIterationResult& out, double utc_time, int ofnum, int pieces,
                    double solve_time, double create_time, double loop_time,
                    const std::string& reason);
  void postBehaviorGroups(HelmIterationResult& out);
  void postAllStop(HelmIterationResult& out);
  void setAllStop(const std::string& reason, HelmIterationResult& out);
  // IVPHELM_ALLSTOP is posted only when the reason changes.
  void postAllStopReason(HelmIterationResult& out);
  void applyOverride();
  // Standby and primary roles (guide §5.7); true when this iteration ends here.
  bool standbyIteration(HelmIterationResult& out);
  bool checkDisabled(HelmIterationResult& out);
  // A behavior's posts since its last run, through the duplication filter.
  void collectMessages(Slot& slot, HelmIterationResult& out);
  void addPost(HelmIterationResult& out, VarDataPair post, const std::string& behavior);
  void releaseHeldMessages(HelmIterationResult& out);
  void postInitializations(HelmIterationResult& out, bool deferred);
  void postOnce(HelmIterationResult& out, const std::string& var, const std::string& value,
                const std::string& aux = "");
  void postOnce(HelmIterationResult& out, const std::string& var, double value);
  std::string stateVars() const;
  std::string updateVars() const;
  std::string decisionVarName(const std::string& domain_var) const;
  void noteMail(const std::string& var, const std::string& value, double msg_time);

  HelmOptions m_options;
  const BehaviorRegistry& m_registry;
  InfoBuffer m_buffer;
  ModeSet m_modes;
  DuplicationFilter m_filter;
  HelmSummary m_summary;
  HelmStatus m_status;
  std::vector<std::unique_ptr<Slot>> m_slots;
  std::vector<std::unique_ptr<Slot>> m_template_slots;  // spawn templates until onHelmStart
  std::vector<Template> m_templates;
  std::vector<Initialization> m_inits;
  std::vector<std::string> m_bhv_files;
  std::vector<std::string> m_problems;
  std::vector<std::string> m_config_report;
  std::vector<LifeEvent> m_life_events;  // this iteration's, posted before the summary
  // The behaviors' posts of this iteration, applied to the info buffer when it ends, so the
  // next iteration sees them whether or not their echo from the MOOSDB has arrived.
  std::vector<VarDataPair> m_own_posts;
  unsigned long m_behaviors_ever = 0;

  HelmState m_state = HelmState::Park;
  bool m_helm_started = false;  // first DRIVE seen (startup life events, onHelmStart)
  unsigned long m_iteration = 0;
  unsigned long m_iterate_calls = 0;
  std::string m_allstop;
  std::string m_last_allstop_posted;
  // What parking says on IVPHELM_ALLSTOP: ManualOverride, or the all-stop that parked it.
  std::string m_park_reason = "ManualOverride";
  std::map<std::string, std::string> m_last_helm_posts;  // for post-on-change helm vars
  std::vector<double> m_last_decision;

  std::vector<std::pair<std::string, VarDataPair>> m_held;  // behavior name, post
  std::set<std::string> m_apps_seen;

  // Another helm's heartbeat: its last IVPHELM_STATE and when it came.
  std::string m_other_state;
  double m_other_time = 0;
  bool m_took_over = false;

  // The latest MOOS_MANUAL_OVERRIDE-style request, by message time (latest wins).
  std::string m_override_request;  // "", "true" or "false"
  double m_override_time = -1;
  bool m_override_pending = false;
  int m_warnings = 0;
};
