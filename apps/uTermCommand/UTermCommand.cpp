#include "UTermCommand.h"

#include "MOOSTime.h"

UTermCommand::UTermCommand() {
  SetAppSynopsis(
      "Pokes the MOOSDB with pre-set variable-value pairs chosen by their cues at a prompt: "
      "typing narrows the list, TAB completes, ENTER posts the selected one, the arrows walk "
      "the history.");
  Params().add(
      "cmd", "cue --> variable --> value", "", "a pre-set poke (several lines)",
      [this](const std::string& v, std::string& why) { return commands_.add(v, why); }, true);
  Interface().publishes("<configured>", "the variable of a selected cue, with its value");
}

void UTermCommand::PrintExample(std::ostream& out) const {
  out << "===============================================================\n"
      << "uTermCommand Example MOOS Configuration\n"
      << "===============================================================\n\n"
      << "ProcessConfig = uTermCommand\n{\n"
      << "  cmd = override_true  --> MOOS_MANUAL_OVERRIDE --> true\n"
      << "  cmd = override_false --> MOOS_MANUAL_OVERRIDE --> false\n"
      << "  cmd = deploy_true    --> DEPLOY               --> true\n"
      << "  cmd = deploy_false   --> DEPLOY               --> false\n"
      << "  cmd = return_true    --> RETURN               --> true\n"
      << "  cmd = return_false   --> RETURN               --> false\n}\n";
}

bool UTermCommand::OnStartUp() {
  input_ = std::make_unique<ConsoleInput>();
  return true;
}

void UTermCommand::Type(const std::string& keys) {
  if (keys.empty()) return;
  for (const TermCommands::Command& c : commands_.type(keys)) {
    const PokeValue v = c.poke.valueAt(MOOSTime());
    if (v.is_double)
      Notify(c.var, v.dval);
    else
      Notify(c.var, v.sval);
    last_post_ = c.var + " = " + (v.is_double ? c.value : "\"" + v.sval + "\"");
  }
  redraw_ = true;
}

bool UTermCommand::Iterate() {
  Type(input_->readAvailable());
  if (redraw_) {
    redraw_ = false;
    std::string s = commands_.screen();
    if (!last_post_.empty()) s = "(posted " + last_post_ + ")\n\n" + s;
    screen_.write(s, MOOSRealTime());
  }
  return true;
}
