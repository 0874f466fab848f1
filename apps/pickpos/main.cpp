// pickpos: starting positions, names, colors, speeds and groups for a fleet, one line per
// vehicle, as the original mission scripts ask for them (init_field.sh).
#include <iostream>
#include <random>

#include "PickPos.h"

namespace {
void help(std::ostream& out) {
  out << "Usage: pickpos --amt=N <what> [OPTIONS]\n\n"
      << "Prints one line per vehicle: what to give N vehicles.\n\n"
      << "What (one kind per call):\n"
      << "  --poly=x,y:x,y:...    Random positions inside the polygon (also --polygon=)\n"
      << "  --posfile=<file>      Random lines of a file of positions\n"
      << "  --vnames[=a,b,...]    Vehicle names: the fixed list (abe, ben, ...) or yours\n"
      << "  --colors[=a,b,...]    Vehicle colors: the fixed list (yellow, red, ...) or yours\n"
      << "  --spd=min:max         Speeds, uniform in [min, max]\n"
      << "  --grps=a,b[:alt]      Groups: in blocks, or taken in turn with :alt\n\n"
      << "Options:\n"
      << "  --amt=N               How many vehicles (default 1)\n"
      << "  --hdg=H | --hdg=X,Y,D With positions: heading H, or towards X,Y give or take D\n"
      << "  --buffer=M            Metres kept between positions (default 10)\n"
      << "  --maxtries=N          Tries per position (default 1000)\n"
      << "  --psnap=V --hsnap=V --ssnap=V  Snap positions (0.1), headings (1), speeds (0.1)\n"
      << "  --reverse_names, -r   The fixed names from the end of the list\n"
      << "  --seed=N              Repeatable random picks (ours)\n"
      << "  --verbose             Say what is picked on stderr\n"
      << "  --help, -h            This help\n"
      << "  --version, -v         The release\n";
}
}  // namespace

int main(int argc, char* argv[]) {
  std::string error;
  auto options = PickPosOptions::parse({argv + 1, argv + argc}, error);
  if (!options) {
    std::cerr << "pickpos: " << error << "\n";
    return 1;
  }
  if (options->help) return help(std::cout), 0;
  if (options->version) return std::cout << "pickpos (moosivp) " << MOOSIVP_VERSION << "\n", 0;
  std::mt19937 rng(options->seed ? *options->seed : std::random_device{}());
  auto lines = pickLines(*options, rng, error);
  if (!lines) {
    std::cerr << "pickpos: " << error << "\n";
    return 1;
  }
  if (options->verbose)
    std::cerr << "pickpos: " << lines->size() << " line(s) for " << options->amt << " vehicle(s)\n";
  for (const std::string& line : *lines) std::cout << line << "\n";
  return 0;
}
