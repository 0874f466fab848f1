// What pMissionMatrix runs (docs/pmissionmatrix.md): missions, each N times, over a grid of
// launch.sh arguments, parsed from its command line and laid out as one run per cell, each in
// a folder of its own.
#pragma once

#include <optional>
#include <string>
#include <vector>

// A mission folder and how its launch.sh is driven.
struct MatrixMission {
  std::string given;   // as on the command line
  std::string folder;  // absolute
  std::string launch;  // <folder>/launch.sh
  std::string name;    // the folder's name
  // Ours (missions/*/launch.sh, through launch_mission.sh): it runs to the grade itself,
  // takes --dir= and picks free ports. Otherwise the original's conventions: launch.sh
  // --xlaunched --nogui returns once launched, on the mission's own fixed ports.
  bool ours = false;
};

struct MatrixOptions {
  std::vector<std::string> missions;
  int runs = 1;                                     // repetitions of every cell
  int jobs = 1;                                     // runs at a time
  std::vector<std::string> args;                    // launch.sh arguments of every run
  std::vector<std::vector<std::string>> dims;       // grid dimensions: alternative argument strings
  std::string out;                                  // results folder
  double timeout = 1800;                            // real seconds a run may take
  std::string finish = "MISSION_EVALUATED = true";  // original style: the end, for uQueryDB
  std::string query;                                // original style: the .moos uQueryDB reads
  std::vector<std::string> vars;  // more result columns: final values from the logs
  bool isolate = true;            // original style: a network namespace per run
  std::optional<bool> progress;   // default: when stdout is a terminal
  bool dry_run = false;
};

// Nothing (with `error`) on a bad command line; `help` set for --help.
std::optional<MatrixOptions> parseMatrixCommandLine(const std::vector<std::string>& args,
                                                    std::string& error, bool& help);
extern const char* const kMatrixHelp;

// "a|b|c" alternatives, each expanded for {1..8} (a whole-number range) and {x,y,z} (a list),
// in order: "--seed={1..3}" -> --seed=1, --seed=2, --seed=3. An empty alternative is allowed
// (no argument). {run} and {rep} are left for the run (below).
std::vector<std::string> expandAlternatives(const std::string& spec);

// Splits an argument string into arguments at blanks ("--amt=2 --rand").
std::vector<std::string> splitArgs(const std::string& text);

// Nothing (with `error`) if the folder has no launch.sh.
std::optional<MatrixMission> inspectMission(const std::string& path, std::string& error);

struct MatrixRun {
  int index = 0;  // 1-based, in plan order
  int rep = 0;    // 1-based repetition of its cell
  size_t mission = 0;
  std::vector<std::string> args;  // with {run} and {rep} replaced
  std::string cell;               // the grid's arguments, as a label ("" for none)
  std::string dir;                // <out>/run_<index>
};

// Every mission x every combination of the dimensions (first dimension slowest) x runs.
std::vector<MatrixRun> planRuns(const std::vector<MatrixMission>& missions,
                                const MatrixOptions& options);
