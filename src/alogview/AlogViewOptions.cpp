#include "AlogViewOptions.h"

#include "MBUtils.h"

namespace {

bool number(const std::string& text, double& out) { return setDoubleOnString(out, text); }

bool geometry(const std::string& g, int& w, int& h) {
  if (g == "xsmall") return w = 770, h = 605, true;
  if (g == "small") return w = 980, h = 770, true;
  if (g == "medium") return w = 1190, h = 935, true;
  if (g == "large") return w = 1400, h = 1100, true;
  const size_t x = g.find('x');
  if (x == std::string::npos) return false;
  int ww = 0, hh = 0;
  if (!setIntOnString(ww, g.substr(0, x)) || !setIntOnString(hh, g.substr(x + 1))) return false;
  if (ww < 16 || hh < 16 || ww > 8192 || hh > 8192) return false;
  w = ww, h = hh;
  return true;
}

// One option ("--name=value", "-q", or a file name); false with `why` on an error.
bool applyOne(const std::string& arg, AlogViewOptions& o, std::string& why) {
  if (arg.empty()) return true;
  if (arg[0] != '-') {
    if (strEnds(arg, ".alog") || strEnds(arg, ".alog.gz") || strEnds(arg, ".gz")) {
      o.files.push_back(arg);
      return true;
    }
    o.warnings.push_back("not an .alog file or an option: " + arg);
    return true;
  }
  std::string name = arg, value;
  while (!name.empty() && name[0] == '-') name.erase(0, 1);
  const size_t eq = name.find('=');
  const bool has_value = eq != std::string::npos;
  if (has_value) value = name.substr(eq + 1), name = name.substr(0, eq);
  auto num = [&](double& target) {
    if (number(value, target)) return true;
    why = "--" + name + " wants a number, not '" + value + "'";
    return false;
  };
  auto opt_num = [&](std::optional<double>& target) {
    double d = 0;
    if (!num(d)) return false;
    target = d;
    return true;
  };
  if (name == "h" || name == "help") return o.help = true, true;
  if (name == "v" || name == "version") return o.version = true, true;
  if (name == "vb" || name == "verbose") return o.verbose = true, true;
  if (name == "w" || name == "web") return o.web = true, true;
  if (name == "q" || name == "quick") return o.quick = true, true;
  if (!has_value) {
    o.warnings.push_back("unknown option: " + arg);
    return true;
  }
  if (name == "bg") return o.backgrounds.push_back(value), true;
  if (name == "lp") return o.left_plot.push_back(value), true;
  if (name == "rp") return o.right_plot.push_back(value), true;
  if (name == "bv") return o.bhv_vars.push_back(value), true;
  if (name == "grep") return o.grep.push_back(value), true;
  if (name == "detached") return o.detached.push_back(value), true;
  if (name == "altnav") return o.alt_nav = value, true;
  if (name == "alc") return true;  // read before parsing
  if (name == "nowtime") return opt_num(o.now_time);
  if (name == "mintime") return opt_num(o.min_time);
  if (name == "maxtime") return opt_num(o.max_time);
  if (name == "zoom") return num(o.zoom);
  if (name == "panx") return num(o.pan_x);
  if (name == "pany") return num(o.pan_y);
  if (name == "geometry") {
    if (geometry(value, o.width, o.height)) return true;
    why = "--geometry wants xsmall, small, medium, large or WxH, not '" + value + "'";
    return false;
  }
  if (name == "png") return o.png = value, true;
  if (name == "timelapse") return o.timelapse = value, true;
  if (name == "time") return opt_num(o.time);
  if (name == "step") {
    if (!num(o.step)) return false;
    if (o.step > 0) return true;
    why = "--step wants a positive number of seconds";
    return false;
  }
  if (name == "http_port") {
    if (setIntOnString(o.http_port, value) && o.http_port >= 0 && o.http_port < 65536) return true;
    why = "--http_port wants a port number, not '" + value + "'";
    return false;
  }
  if (name == "http_bind") return o.http_bind = value, true;
  o.settings.emplace_back(name, value);
  return true;
}

}  // namespace

std::optional<std::string> alcFileOf(const std::vector<std::string>& args) {
  for (const std::string& a : args)
    if (a.starts_with("--alc=")) return a.substr(6);
  return std::nullopt;
}

bool parseAlogViewOptions(const std::vector<std::string>& args, const std::string& files_text,
                          AlogViewOptions& out, std::string& why) {
  for (std::string line : parseString(files_text, '\n')) {
    const size_t comment = line.find("//");
    if (comment != std::string::npos) line.resize(comment);
    line = stripBlankEnds(line);
    if (line.empty()) continue;
    if (line[0] != '-') line = "--" + line;
    if (!applyOne(line, out, why)) return false;
  }
  for (const std::string& a : args)
    if (!applyOne(a, out, why)) return false;
  if (out.files.empty() && !out.help && !out.version) {
    why = "no .alog file given (alogview --help)";
    return false;
  }
  return true;
}

void applySceneOptions(const AlogViewOptions& o, SceneSettings& s,
                       std::vector<std::string>& warnings) {
  for (const auto& [name, value] : o.settings) {
    std::string why;
    if (!s.set(name, value, why))
      warnings.push_back("--" + name + "=" + value + ": " + (why.empty() ? "unknown option" : why));
  }
}

std::string alogViewHelp() {
  return "Usage:\n"
         "  alogview file.alog [another_file.alog] [OPTIONS]\n"
         "\n"
         "Synopsis:\n"
         "  Replays one or more .alog (or .alog.gz) files, typically one per vehicle, on a\n"
         "  page served at http://127.0.0.1:<http_port>/ : the vehicles and their tracks, the\n"
         "  geometry the apps posted, a time slider with play/pause and speed, the helm's\n"
         "  state and behaviors, the IvP functions it posted, any variable's history and\n"
         "  plots. Several logs are synchronised on their LOGSTART times. The logs are\n"
         "  indexed as they are read, never loaded whole. With --png or --timelapse it\n"
         "  renders frames with OSMesa instead and exits.\n"
         "\n"
         "Options:\n"
         "  -h,--help        Displays this help message\n"
         "  -v,--version     Displays the current release version\n"
         "  -vb,--verbose    Verbose output\n"
         "  --bg=file.tif    A background image (repeatable)\n"
         "  --lp=VEH:VAR     Starting left log plot   (e.g. --lp=henry:NAV_X)\n"
         "  --rp=VEH:VAR     Starting right log plot  (e.g. --rp=NAV_SPEED)\n"
         "  --bv=BHV:VAR     Scope var shown with a behavior's IvP function\n"
         "  --nowtime=val    The initial time (mission seconds)\n"
         "  --mintime=val    Replay no time below this\n"
         "  --maxtime=val    Replay no time above this\n"
         "  --quick,-q       Quick start (no geo shapes)\n"
         "  --zoom=val       Initial zoom (default 1)\n"
         "  --panx=val       Initial pan x (default 0)\n"
         "  --pany=val       Initial pan y (default 0)\n"
         "  --alc=FILE       Read options from FILE (as from ./.alogview)\n"
         "  --geometry=xsmall|small|medium|large|WxH  Picture size (770x605, 980x770,\n"
         "                   1190x935, 1400x1100) of --png frames\n"
         "  --<setting>=val  Any viewer setting: hash_viewable, tiff_viewable, hash_delta,\n"
         "                   vehicles_viewable, trails_viewable, trails_color,\n"
         "                   <kind>_viewable_all, <kind>_viewable_labels ...\n"
         "  --web,-w         Print the page's address and keep serving\n"
         "\n"
         "  --png=OUT.png    Render the frame at --time=T (mission seconds) and exit\n"
         "  --time=T         The time of the --png frame (default: the end)\n"
         "  --timelapse=DIR  Write one PNG per --step=S seconds (default 10) into DIR\n"
         "  --http_port=N    Serve the page on port N (default 9090; 0: any free port)\n"
         "  --http_bind=ADDR Serve on ADDR (default 127.0.0.1)\n"
         "\n"
         "Keys on the page:\n"
         "  [ ]  step back/forward 1 s     { } or < >  5 s    ctrl-[ ctrl-]  0.1 s\n"
         "  a z  replay faster/slower (x2 up to 64, /2 down to 1/8)   space  pause/play\n"
         "\n"
         "Further Notes:\n"
         "  (1) Multiple .alog files ok - typically one per vehicle\n"
         "  (2) See also: alogscan, alogrm, alogclip, aloggrep, alogsort, alogiter, aloghelm\n"
         "  (3) Options may also be read from a .alogview file in the launch folder\n";
}
