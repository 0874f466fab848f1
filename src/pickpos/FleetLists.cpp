#include "FleetLists.h"

const std::vector<std::string>& fleetNames() {
  static const std::vector<std::string> names = {
      "abe",  "ben",  "cal",  "deb",  "eve",  "fin",  "gil",  "hix",  "ike",  "jim",  "kim",
      "lou",  "max",  "ned",  "oak",  "pal",  "que",  "ray",  "sam",  "tim",  "ula",  "val",
      "wes",  "xiu",  "yen",  "zan",  "apia", "baka", "cary", "doha", "evie", "fahy", "galt",
      "hays", "iola", "jing", "kiev", "lima", "mesa", "nuuk", "oslo", "pace", "quay", "rome",
      "sako", "troy", "ubly", "vimy", "waco", "xane", "york", "zahl"};
  return names;
}

const std::vector<std::string>& fleetColors() {
  static const std::vector<std::string> colors = {
      "yellow",   "red",       "dodger_blue", "green", "purple", "orange", "white", "dark_green",
      "dark_red", "cyan",      "coral",       "brown", "bisque", "white",  "pink",  "darkslateblue",
      "brown",    "burlywood", "goldenrod",   "ivory", "khaki",  "lime",   "peru",  "powderblue",
      "plum",     "sienna",    "sandybrown",  "navy",  "olive",  "magenta"};
  return colors;
}
