// uMAC (users guide 90.3): the terminal appcast viewer. It subscribes to APPCAST, files each
// appcast in an AppCastTree, posts the appcast requests of its refresh mode
// (ViewerRequests), reads keys (MACKeys) and draws the screen (macReport) when something it
// shows changed, at most once per 0.6 s of real time, at once after a key.
//
// Ours: --reports=N draws N screens and exits (scripts and tests); -t is accepted, as the
// original's launch scripts pass it, and changes nothing (docs/umac.md).
#pragma once

#include <memory>
#include <optional>
#include <ostream>

#include "AppCastTree.h"
#include "CMOOSApp.h"
#include "ConsoleInput.h"
#include "MACKeys.h"
#include "MACView.h"
#include "ReportScreen.h"
#include "ViewerRequests.h"

class UMAC : public CMOOSApp {
 public:
  static constexpr double kTermReportInterval = 0.6;  // real seconds between screens

  UMAC();

  // The screen as it would be drawn now (no terminal escapes).
  std::string Screen() const;
  const AppCastTree& Tree() const { return tree_; }
  const MACView& View() const { return view_; }
  // Applies typed characters as the keyboard would.
  void Type(const std::string& keys);

  void PrintHelp(std::ostream& out) const override;

 protected:
  bool OnStartUp() override;
  bool OnConnectToServer() override;
  bool OnNewMail(MOOSMSG_LIST& mail) override;
  bool Iterate() override;

 private:
  void PostRequests(const std::vector<RequestPost>& posts);
  bool Shows(const AppCast& cast) const;
  void Draw();

  AppCastTree tree_;
  MACView view_;
  MACKeys keys_{view_, tree_};
  std::unique_ptr<ViewerRequests> requests_;
  std::unique_ptr<ConsoleInput> input_;
  ReportScreen screen_;
  std::optional<unsigned> max_reports_;
  unsigned iteration_ = 0;
  bool changed_ = true;  // the first screen comes without waiting for mail
  bool redraw_now_ = false;
};
