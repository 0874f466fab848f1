// uHelmScope (users guide ch. 47): the terminal helm scope. The model and screens are in
// src/helmscope; this class registers for what the model reads (and every post of the helm,
// for the behavior posts), asks the helm for a complete summary (IVPHELM_REJOURNAL), feeds
// the model mail and keys, and draws a screen when the refresh mode says so. The screen is
// also its appcast.
//
// Ours: --reports=N draws N screens and exits (scripts and tests), as uMAC's does.
#pragma once

#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "AppCastingMOOSApp.h"
#include "ConsoleInput.h"
#include "HelmScope.h"
#include "ReportScreen.h"

struct HelmScopeCommandLine {
  std::vector<std::string> vars;  // MOOS variables named on the command line
  bool clean = false, noscope = false, noposts = false, novirgins = false;
  bool streaming = false, trunc = false;
  std::optional<unsigned> reports;
  // Arguments for the MOOS app framework: everything but the scoped variables.
  std::vector<std::string> framework;
  // argv[1..] split: a word not ending in .moos and not a switch is a variable (47.5).
  static HelmScopeCommandLine parse(const std::vector<std::string>& args);
};

class UHelmScope : public AppCastingMOOSApp {
 public:
  static constexpr double kThrottle = 0.6;  // real seconds between streaming screens ('r')

  explicit UHelmScope(HelmScopeCommandLine cl);

  void PrintHelp(std::ostream& out) const override;
  void PrintExample(std::ostream& out) const override;
  std::string Screen() const;
  const HelmScope& Model() const { return *scope_; }
  void Type(const std::string& keys);

 protected:
  bool OnStartUp() override;
  bool OnConnectToServer() override;
  bool OnNewMail(MOOSMSG_LIST& mail) override;
  bool Iterate() override;
  bool buildReport() override;

 private:
  void Subscribe();
  void Draw();

  HelmScopeCommandLine cl_;
  HelmScopeSettings settings_;
  std::vector<std::string> config_vars_;
  std::unique_ptr<HelmScope> scope_;
  std::unique_ptr<ConsoleInput> input_;
  ReportScreen screen_;
  std::vector<std::string> registered_;
  bool redraw_now_ = true;
};
