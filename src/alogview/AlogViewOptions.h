// alogview's command line (users guide 88.13), also read from a `.alogview` file in the
// folder it is started in and from --alc=FILE: one option a line, with or without its
// leading dashes ("hash_viewable=true", "--bg=MIT_SP.tif"; '//' starts a comment). The
// command line is applied last, so it wins.
//
// Ours beyond the original's: --png=OUT.png --time=T renders one frame with OSMesa and exits;
// --timelapse=DIR --step=S writes one PNG per S seconds of mission time; --http_port=N and
// --http_bind=ADDR say where the replay page is served (default 127.0.0.1:9090).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "SceneSettings.h"

struct AlogViewOptions {
  std::vector<std::string> files;
  std::vector<std::string> backgrounds;  // --bg
  std::optional<double> now_time, min_time, max_time;
  double zoom = 1, pan_x = 0, pan_y = 0;
  bool quick = false;
  bool verbose = false;
  bool help = false, version = false, web = false;
  int width = 1190, height = 935;                  // --geometry (medium)
  std::vector<std::string> left_plot, right_plot;  // --lp / --rp VEH:VAR
  std::vector<std::string> bhv_vars;               // --bv BHV:VAR
  std::vector<std::string> grep;
  std::vector<std::string> detached;
  std::string alt_nav;
  // Ours.
  std::string png, timelapse;
  std::optional<double> time;
  double step = 10;
  int http_port = 9090;
  std::string http_bind = "127.0.0.1";
  // Scene settings given as options (--hash_viewable=true ...), applied in order.
  std::vector<std::pair<std::string, std::string>> settings;

  std::vector<std::string> warnings;  // options not understood
};

// Parses the arguments (argv[1..]) after the option lines of `files_text` (the .alogview /
// --alc contents, may be empty). False with `why` for an error that stops the program.
bool parseAlogViewOptions(const std::vector<std::string>& args, const std::string& files_text,
                          AlogViewOptions& out, std::string& why);
// The --alc=FILE argument, if any (read before parsing).
std::optional<std::string> alcFileOf(const std::vector<std::string>& args);
std::string alogViewHelp();
// Applies the settings options to `s`; the ones refused go to `warnings`.
void applySceneOptions(const AlogViewOptions& o, SceneSettings& s,
                       std::vector<std::string>& warnings);
