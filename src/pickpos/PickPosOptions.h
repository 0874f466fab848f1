// pickpos's command line: how many vehicles, and one kind of thing to pick for them —
// positions (in a polygon, or from a file; optionally with headings), names, colors,
// speeds or groups. Forms the original mission scripts use:
//   pickpos --amt=2 --vnames | --colors | --spd=2:2 | --grps=alpha,bravo:alt
//   pickpos --amt=2 --poly=-30,-30:-30,-135:15,-135:10,-30 --hdg=75,-100,0
#pragma once

#include <optional>
#include <string>
#include <vector>

struct PickPosOptions {
  enum class Kind { None, Positions, Names, Colors, Speeds, Groups };
  Kind kind = Kind::None;
  unsigned amt = 1;

  std::string polygon;  // --poly= / --polygon=
  std::string posfile;  // --posfile=
  double buffer = 10;   // metres kept between picked positions
  unsigned max_tries = 1000;
  double psnap = 0.1, hsnap = 1, ssnap = 0.1;

  // --hdg=H (every vehicle) or --hdg=X,Y,D (towards X,Y, give or take D degrees).
  std::optional<double> heading;
  std::optional<double> toward_x, toward_y;
  double heading_spread = 0;

  std::vector<std::string> names;   // --vnames=a,b (empty: the fixed list)
  bool reverse_names = false;       // -r: the fixed list from its end
  std::vector<std::string> colors;  // --colors=a,b (empty: the fixed list)
  double spd_min = 0, spd_max = 0;  // --spd=min:max
  std::vector<std::string> groups;  // --grps=a,b
  bool groups_alternate = false;    // ...:alt

  std::optional<unsigned> seed;  // --seed=N (ours): repeatable picks
  bool verbose = false;
  bool help = false;
  bool version = false;

  // `args` excludes the program name. Nothing, with `error` set, on a bad command line.
  static std::optional<PickPosOptions> parse(const std::vector<std::string>& args,
                                             std::string& error);
};
