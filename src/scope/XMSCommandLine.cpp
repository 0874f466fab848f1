#include "XMSCommandLine.h"

#include "MBUtils.h"

namespace {

bool optionValue(const std::string& arg, const std::string& name, std::string& value) {
  const std::string prefix = "--" + name + "=";
  if (!strBegins(arg, prefix)) return false;
  value = arg.substr(prefix.size());
  return true;
}

bool isInfoFlag(const std::string& a) {
  return a == "-h" || a == "--help" || a == "-e" || a == "--example" || a == "-i" ||
         a == "--interface" || a == "-v" || a == "--version";
}

}  // namespace

bool XMSCommandLine::takeOption(const std::string& arg) {
  std::string v;
  auto edit = [this](std::function<void(ScopeSettings&)> f) { edits_.push_back(std::move(f)); };
  if (arg == "--all" || arg == "-a") {
    edit([](ScopeSettings& s) { s.display_all = true; });
  } else if (arg == "--clean" || arg == "-c") {
    clean = true;
  } else if (arg == "--novirgins" || arg == "-g") {
    edit([](ScopeSettings& s) { s.display_virgins = false; });
  } else if (arg == "-p") {
    edit([](ScopeSettings& s) { s.refresh_mode = RefreshMode::Paused; });
  } else if (arg == "-s" || arg == "-st") {
    const bool time = arg == "-st";
    edit([time](ScopeSettings& s) {
      s.display_source = true;
      s.display_time = s.display_time || time;
    });
  } else if (arg == "-t") {
    edit([](ScopeSettings& s) { s.setTruncation("25"); });
  } else if (optionValue(arg, "colormap", v)) {
    ColorMap probe;
    if (!probe.add(v)) problems.push_back("bad --colormap (want <MOOSVar>,<color>): " + arg);
    edit([v](ScopeSettings& s) { s.colors.add(v); });
  } else if (optionValue(arg, "colorany", v)) {
    edit([v](ScopeSettings& s) {
      for (const std::string& p : parseString(v, ',')) s.colors.addAny(p);
    });
  } else if (optionValue(arg, "history", v)) {
    v = stripBlankEnds(v);
    edit([v](ScopeSettings& s) { s.history_var = v; });
  } else if (optionValue(arg, "mode", v)) {
    auto mode = refreshModeFromString(v);
    if (!mode)
      problems.push_back("bad --mode (want paused, events or streaming): " + arg);
    else
      edit([m = *mode](ScopeSettings& s) { s.refresh_mode = m; });
  } else if (optionValue(arg, "show", v)) {
    for (const std::string& raw : parseString(v, ',')) {
      const std::string col = tolower(stripBlankEnds(raw));
      if (col == "source")
        edit([](ScopeSettings& s) { s.display_source = true; });
      else if (col == "time")
        edit([](ScopeSettings& s) { s.display_time = true; });
      else if (col == "community")
        edit([](ScopeSettings& s) { s.display_community = true; });
      else if (col == "aux")
        edit([](ScopeSettings& s) { s.display_aux_source = true; });
      else
        problems.push_back("bad --show column \"" + col + "\" (source, time, community, aux)");
    }
  } else if (optionValue(arg, "src", v)) {
    edit([v](ScopeSettings& s) { s.addSources(v); });
  } else if (optionValue(arg, "trunc", v)) {
    ScopeSettings probe;
    if (!probe.setTruncation(v)) problems.push_back("bad --trunc (want 10-1000): " + arg);
    edit([v](ScopeSettings& s) { s.setTruncation(v); });
  } else if (optionValue(arg, "termint", v)) {
    double t = 0;
    if (!setDoubleOnString(t, v) || t < 0 || t > 10)
      problems.push_back("bad --termint (want 0-10 seconds): " + arg);
    else
      edit([t](ScopeSettings& s) { s.term_report_interval = t; });
  } else if (optionValue(arg, "filter", v)) {
    edit([v](ScopeSettings& s) { s.filter = v; });
  } else if (optionValue(arg, "mask", v)) {
    for (const std::string& raw : parseString(v, ',')) {
      const std::string m = tolower(stripBlankEnds(raw));
      if (m == "virgin" || m == "virgins")
        edit([](ScopeSettings& s) { s.display_virgins = false; });
      else if (m == "empty")
        edit([](ScopeSettings& s) { s.display_empty_strings = false; });
      else
        problems.push_back("bad --mask \"" + m + "\" (virgin, empty)");
    }
  } else if (optionValue(arg, "reports", v)) {
    unsigned n = 0;
    if (!setUIntOnString(n, v) || n == 0)
      problems.push_back("bad --reports (want N > 0): " + arg);
    else
      reports = n;
  } else if (optionValue(arg, "alias", v)) {
    alias = v;
  } else {
    return false;
  }
  return true;
}

XMSCommandLine XMSCommandLine::parse(const std::vector<std::string>& args,
                                     const std::function<bool(const std::string&)>& is_block_name) {
  XMSCommandLine cl;
  std::vector<std::string> vars;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    std::string bad;
    if (isMissionFileName(arg)) {
      cl.mission_file = arg;
      cl.framework_args.insert(cl.framework_args.begin(), arg);
    } else if (takeServerOption(arg, cl.server, bad)) {
      if (!bad.empty()) cl.problems.push_back(bad);
    } else if (cl.takeOption(arg)) {
      // handled
    } else if (isInfoFlag(arg) || strBegins(arg, "--moos") || strBegins(arg, "--MOOS")) {
      cl.framework_args.push_back(arg);
    } else if (strBegins(arg, "-")) {
      cl.problems.push_back("unknown option " + arg + " (see --help)");
    } else if (i == 1 && isMissionFileName(args[0]) &&
               (strBegins(arg, "uXMS") || (is_block_name && is_block_name(arg)))) {
      cl.alias = arg;
    } else {
      vars.push_back(arg);
    }
  }
  for (const std::string& v : vars) cl.edits_.push_back([v](ScopeSettings& s) { s.addVars(v); });
  return cl;
}

void XMSCommandLine::apply(ScopeSettings& settings) const {
  if (clean) {
    settings.vars.clear();
    settings.sources.clear();
  }
  for (const auto& e : edits_) e(settings);
}

bool XMSCommandLine::infoOnly() const {
  for (const std::string& a : framework_args)
    if (isInfoFlag(a)) return true;
  return false;
}

std::vector<std::string> XMSCommandLine::frameworkArgs(const std::string& moos_name) const {
  std::vector<std::string> out = framework_args;
  if (!alias.empty()) out.push_back("--alias=" + alias);
  if (server.host) out.push_back(hostArgument(*server.host));
  if (server.port) out.push_back(portArgument(*server.port));
  if (!moos_name.empty()) out.push_back("--moos_name=" + moos_name);
  return out;
}
