// uTermCommand (users guide ch. 62): pre-set pokes chosen by typing their cues at a prompt.
// The table and the prompt are src/termcommand; this app reads the keys each iteration,
// redraws the console when they changed it, and posts what ENTER selected.
#pragma once

#include <memory>
#include <ostream>

#include "CMOOSApp.h"
#include "ConsoleInput.h"
#include "ReportScreen.h"
#include "TermCommands.h"

class UTermCommand : public CMOOSApp {
 public:
  UTermCommand();
  void PrintExample(std::ostream& out) const override;
  const TermCommands& Commands() const { return commands_; }
  // Applies typed keys as the keyboard would.
  void Type(const std::string& keys);

 protected:
  bool OnStartUp() override;
  bool Iterate() override;

 private:
  TermCommands commands_;
  std::unique_ptr<ConsoleInput> input_;
  ReportScreen screen_;
  bool redraw_ = true;
  std::string last_post_;
};
