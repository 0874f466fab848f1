#include "AppCommandLine.h"

#include <cstdlib>

#include "MBUtils.h"

namespace {

std::string undash(const std::string& arg) {
  size_t n = arg.find_first_not_of('-');
  return n == std::string::npos ? std::string() : arg.substr(n);
}

bool isMissionFile(const std::string& arg) {
  return strEnds(arg, ".moos") || strEnds(arg, ".moos++");
}

}  // namespace

AppCommandLine AppCommandLine::parse(int argc, const char* const argv[]) {
  std::vector<std::string> all;
  for (int i = 0; i < argc; ++i) all.emplace_back(argv[i] ? argv[i] : "");
  return parse(all);
}

AppCommandLine AppCommandLine::parse(const std::vector<std::string>& all) {
  AppCommandLine cl;
  if (all.empty()) return cl;
  cl.program = all[0];
  cl.args.assign(all.begin() + 1, all.end());
  for (size_t i = 1; i < all.size(); ++i) {
    const std::string& a = all[i];
    if (a == "-h" || a == "--help" || a == "-help" || a == "--moos_help") {
      cl.help = true;
    } else if (a == "-e" || a == "--example" || a == "-example" || a == "--moos_print_example") {
      cl.example = true;
    } else if (a == "-i" || a == "--interface" || a == "-interface" ||
               a == "--moos_print_interface") {
      cl.interface = true;
    } else if (a == "-v" || a == "--version" || a == "-version" || a == "--moos_print_version") {
      cl.version = true;
    } else if (strBegins(a, "--alias=")) {
      cl.alias = a.substr(8);
    } else if (isMissionFile(a) && a[0] != '-') {
      cl.mission_file = a;
    } else if ((a == "--moos_app_name" || a == "--moos_comms_tick") && i + 1 < all.size()) {
      cl.options[undash(a)] = all[i + 1];
      ++i;
    } else if (a.size() > 1 && a[0] == '-') {
      std::string body = undash(a);
      size_t eq = body.find('=');
      if (eq == std::string::npos)
        cl.flags.insert(body);
      else
        cl.variables[body.substr(0, eq)] = body.substr(eq + 1);
    } else if (i == 2) {
      cl.alias = a;  // pAntler passes the run name second
    } else {
      cl.free.push_back(a);
    }
  }
  if (auto file = cl.value("moos_file")) cl.mission_file = *file;
  return cl;
}

std::optional<std::string> AppCommandLine::value(const std::string& name) const {
  auto it = variables.find(name);
  if (it == variables.end()) return std::nullopt;
  return it->second;
}

std::optional<double> AppCommandLine::timeWarp() const {
  auto v = value("moos_time_warp");
  if (!v) v = value("MOOSTimeWarp");
  if (!v || !isNumber(*v)) return std::nullopt;
  double w = std::atof(v->c_str());
  if (w <= 0 || w > 1e6) return std::nullopt;
  return w;
}
