#include "RunLine.h"

#include "MBUtils.h"

namespace {

void parseBool(const std::string& key, const std::string& value, bool& result,
               std::vector<std::string>& problems) {
  std::string v = tolower(value);
  if (v == "true" || v == "1")
    result = true;
  else if (v == "false" || v == "0")
    result = false;
  else
    problems.push_back(key + " expects true or false, not \"" + value + "\"");
}

}  // namespace

RunLineParse parseRunLine(const std::string& value, int line) {
  RunLineParse result;
  std::string text = removeWhite(value);
  RunLine run;
  run.line = line;
  std::string options;
  size_t at = text.find('@');
  if (at == std::string::npos) {
    run.program = text;
    // The original launches `pX~alias` literally here; say why that will fail.
    if (size_t tilde = text.find('~'); tilde != std::string::npos)
      result.problems.push_back(
          "'~' without '@': the whole of \"" + text +
          "\" is taken as the program name (write `Run = " + text.substr(0, tilde) +
          " @ NewConsole = false ~ " + text.substr(tilde + 1) + "`)");
  } else {
    run.program = text.substr(0, at);
    std::string rest = text.substr(at + 1);
    size_t tilde = rest.find('~');
    options = rest.substr(0, tilde);
    if (tilde != std::string::npos) {
      size_t comma = rest.find(',', tilde);
      run.moos_name =
          rest.substr(tilde + 1, comma == std::string::npos ? comma : comma - tilde - 1);
    }
  }
  if (run.program.empty()) {
    result.problems.push_back("no process specified - RUN=???");
    return result;
  }
  if (run.program.back() == '/') {
    result.problems.push_back("Error in configuration  -MOOS Name cannot end in \" / \" : " +
                              run.program);
    return result;
  }
  if (run.moos_name.empty()) {
    size_t slash = run.program.rfind('/');
    run.moos_name = slash == std::string::npos ? run.program : run.program.substr(slash + 1);
  }

  for (const std::string& item : parseString(options, ',')) {
    if (item.empty()) continue;
    std::string v = item;
    std::string key = biteString(v, '=');
    if (MOOSStrCmp(key, "NewConsole")) {
      parseBool(key, v, run.new_console, result.problems);
    } else if (MOOSStrCmp(key, "InhibitMOOSParams")) {
      parseBool(key, v, run.inhibit_moos_params, result.problems);
    } else if (MOOSStrCmp(key, "PATH")) {
      run.path = v;
    } else if (MOOSStrCmp(key, "ExtraProcessParams")) {
      run.extra_params = v;
    } else if (key == "XConfig") {  // case-sensitive in the original
      run.xconfig = v;
    } else if (MOOSStrCmp(key, "AntlerID")) {
      run.antler_id = v;
    }
    // Other keys (Win32Config, typos) are ignored, as in the original.
  }
  result.run = run;
  return result;
}
