#include "SceneColor.h"

#include <algorithm>
#include <cstdio>
#include <unordered_map>

#include "MBUtils.h"

namespace {

// The Colors appendix (guide ch. 21), plus the guide's two spellings "tomatao" and
// "pelegoldenrod" next to the usual ones, and the grayNN shades missions use (gray70).
const std::unordered_map<std::string, unsigned>& namedColors() {
  static const std::unordered_map<std::string, unsigned> table = {{"antiquewhite", 0xfaebd7},
                                                                  {"aqua", 0x00ffff},
                                                                  {"aquamarine", 0x7fffd4},
                                                                  {"azure", 0xf0ffff},
                                                                  {"beige", 0xf5f5dc},
                                                                  {"bisque", 0xffe4c4},
                                                                  {"black", 0x000000},
                                                                  {"blanchedalmond", 0xffebcd},
                                                                  {"blue", 0x0000ff},
                                                                  {"blueviolet", 0x8a2be2},
                                                                  {"brown", 0xa52a2a},
                                                                  {"burlywood", 0xdeb887},
                                                                  {"cadetblue", 0x5f9ea0},
                                                                  {"chartreuse", 0x7fff00},
                                                                  {"chocolate", 0xd2691e},
                                                                  {"coral", 0xff7f50},
                                                                  {"cornsilk", 0xfff8dc},
                                                                  {"cornflowerblue", 0x6495ed},
                                                                  {"crimson", 0xde143c},
                                                                  {"cyan", 0x00ffff},
                                                                  {"darkblue", 0x00008b},
                                                                  {"darkcyan", 0x008b8b},
                                                                  {"darkgoldenrod", 0xb8860b},
                                                                  {"darkgray", 0xa9a9a9},
                                                                  {"darkgreen", 0x006400},
                                                                  {"darkkhaki", 0xbdb76b},
                                                                  {"darkmagenta", 0x8b008b},
                                                                  {"darkolivegreen", 0x556b2f},
                                                                  {"darkorange", 0xff8c00},
                                                                  {"darkorchid", 0x9932cc},
                                                                  {"darkred", 0x8b0000},
                                                                  {"darksalmon", 0xe9967a},
                                                                  {"darkseagreen", 0x8fbc8f},
                                                                  {"darkslateblue", 0x483d8b},
                                                                  {"darkslategray", 0x2f4f4f},
                                                                  {"darkturquoise", 0x00ced1},
                                                                  {"darkviolet", 0x9400d3},
                                                                  {"deeppink", 0xff1493},
                                                                  {"deepskyblue", 0x00bfff},
                                                                  {"dimgray", 0x696969},
                                                                  {"dodgerblue", 0x1e90ff},
                                                                  {"firebrick", 0xb22222},
                                                                  {"floralwhite", 0xfffaf0},
                                                                  {"forestgreen", 0x228b22},
                                                                  {"fuchsia", 0xff00ff},
                                                                  {"gainsboro", 0xdcdcdc},
                                                                  {"ghostwhite", 0xf8f8ff},
                                                                  {"gold", 0xffd700},
                                                                  {"goldenrod", 0xdaa520},
                                                                  {"gray", 0x808080},
                                                                  {"grey", 0x808080},
                                                                  {"green", 0x008000},
                                                                  {"greenyellow", 0xadff2f},
                                                                  {"honeydew", 0xf0fff0},
                                                                  {"hotpink", 0xff69b4},
                                                                  {"indianred", 0xcd5c5c},
                                                                  {"ivory", 0xfffff0},
                                                                  {"lavender", 0xe6e6fa},
                                                                  {"lawngreen", 0x7cfc00},
                                                                  {"lightblue", 0xadd8e6},
                                                                  {"lightcyan", 0xe0ffff},
                                                                  {"lightgray", 0xd3d3d3},
                                                                  {"lightpink", 0xffb6c1},
                                                                  {"lightseagreen", 0x20b2aa},
                                                                  {"lightslategray", 0x778899},
                                                                  {"lightyellow", 0xffffe0},
                                                                  {"limegreen", 0x32cd32},
                                                                  {"magenta", 0xff00ff},
                                                                  {"mediumblue", 0x0000cd},
                                                                  {"mediumseagreen", 0x3cb371},
                                                                  {"mediumspringgreen", 0x00fa9a},
                                                                  {"mediumvioletred", 0xc71585},
                                                                  {"mintcream", 0xf5fffa},
                                                                  {"moccasin", 0xffe4b5},
                                                                  {"navy", 0x000080},
                                                                  {"olive", 0x808000},
                                                                  {"orange", 0xffa500},
                                                                  {"orchid", 0xda70d6},
                                                                  {"paleturquoise", 0xafeeee},
                                                                  {"papayawhip", 0xffefd5},
                                                                  {"pelegoldenrod", 0xeee8aa},
                                                                  {"palegoldenrod", 0xeee8aa},
                                                                  {"pink", 0xffc0cb},
                                                                  {"powderblue", 0xb0e0e6},
                                                                  {"red", 0xff0000},
                                                                  {"royalblue", 0x4169e1},
                                                                  {"salmon", 0xfa8072},
                                                                  {"seagreen", 0x2e8b57},
                                                                  {"sienna", 0xa0522d},
                                                                  {"skyblue", 0x87ceeb},
                                                                  {"slategray", 0x708090},
                                                                  {"springgreen", 0x00ff7f},
                                                                  {"tan", 0xd2b48c},
                                                                  {"thistle", 0xd8bfd8},
                                                                  {"turquoise", 0x40e0d0},
                                                                  {"wheat", 0xf5deb3},
                                                                  {"indigo", 0x4b0082},
                                                                  {"khaki", 0xf0e68c},
                                                                  {"lavenderblush", 0xfff0f5},
                                                                  {"lemonchiffon", 0xfffacd},
                                                                  {"lightcoral", 0xf08080},
                                                                  {"lightgoldenrod", 0xfafad2},
                                                                  {"lightgreen", 0x90ee90},
                                                                  {"lightsalmon", 0xffa07a},
                                                                  {"lightskyblue", 0x87cefa},
                                                                  {"lightsteelblue", 0xb0c4de},
                                                                  {"lime", 0x00ff00},
                                                                  {"linen", 0xfaf0e6},
                                                                  {"maroon", 0x800000},
                                                                  {"mediumorchid", 0xba55d3},
                                                                  {"mediumslateblue", 0x7b68ee},
                                                                  {"mediumturquoise", 0x48d1cc},
                                                                  {"midnightblue", 0x191970},
                                                                  {"mistyrose", 0xffe4e1},
                                                                  {"navajowhite", 0xffdead},
                                                                  {"oldlace", 0xfdf5e6},
                                                                  {"olivedrab", 0x6b8e23},
                                                                  {"orangered", 0xff4500},
                                                                  {"palegreen", 0x98fb98},
                                                                  {"palevioletred", 0xdb7093},
                                                                  {"peachpuff", 0xffdab9},
                                                                  {"peru", 0xcd853f},
                                                                  {"plum", 0xdda0dd},
                                                                  {"purple", 0x800080},
                                                                  {"rosybrown", 0xbc8f8f},
                                                                  {"saddlebrown", 0x8b4513},
                                                                  {"sandybrown", 0xf4a460},
                                                                  {"seashell", 0xfff5ee},
                                                                  {"silver", 0xc0c0c0},
                                                                  {"slateblue", 0x6a5acd},
                                                                  {"snow", 0xfffafa},
                                                                  {"steelblue", 0x4682b4},
                                                                  {"teal", 0x008080},
                                                                  {"tomatao", 0xff6347},
                                                                  {"tomato", 0xff6347},
                                                                  {"violet", 0xee82ee},
                                                                  {"white", 0xffffff},
                                                                  {"whitesmoke", 0xf5f5f5},
                                                                  {"yellowgreen", 0x9acd32},
                                                                  {"yellow", 0xffff00}};
  return table;
}

SceneColor fromRGB(unsigned rgb) {
  return {((rgb >> 16) & 0xff) / 255.0, ((rgb >> 8) & 0xff) / 255.0, (rgb & 0xff) / 255.0};
}

// The three components of "a,b,c" with one delimiter of ",%$#".
std::optional<std::vector<std::string>> threeParts(const std::string& s) {
  for (char d : {',', '%', '$', '#'}) {
    if (s.find(d) == std::string::npos) continue;
    std::vector<std::string> parts = parseString(s, d);
    if (parts.size() != 3) return std::nullopt;
    return parts;
  }
  return std::nullopt;
}

}  // namespace

std::string SceneColor::hex() const {
  if (invisible) return "";
  auto c = [](double v) { return static_cast<int>(std::clamp(v, 0.0, 1.0) * 255 + 0.5); };
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c(r), c(g), c(b));
  return buf;
}

std::optional<SceneColor> parseColor(const std::string& spec) {
  std::string s = tolower(removeWhite(spec));
  if (s.empty()) return std::nullopt;
  if (s == "invisible" || s == "empty" || s == "off") {
    SceneColor c;
    c.invisible = true;
    return c;
  }
  if (strBegins(s, "hex:") || strBegins(s, "hex")) {
    const std::string body = s.substr(s[3] == ':' ? 4 : 3);
    auto parts = threeParts(body);
    if (!parts) return std::nullopt;
    double v[3];
    for (int i = 0; i < 3; ++i) {
      const std::string& p = (*parts)[i];
      if (p.empty() || p.size() > 2 || p.find_first_not_of("0123456789abcdef") != std::string::npos)
        return std::nullopt;
      v[i] = std::stoi(p, nullptr, 16) / 255.0;
    }
    return SceneColor{v[0], v[1], v[2]};
  }
  if (auto parts = threeParts(s)) {
    double v[3];
    for (int i = 0; i < 3; ++i)
      if (!setDoubleOnString(v[i], (*parts)[i]) || v[i] < 0 || v[i] > 1) return std::nullopt;
    return SceneColor{v[0], v[1], v[2]};
  }
  s = findReplace(s, "_", "");
  const auto& table = namedColors();
  if (auto it = table.find(s); it != table.end()) return fromRGB(it->second);
  // grayNN / greyNN: NN percent of white, as X11 defines them.
  if ((strBegins(s, "gray") || strBegins(s, "grey")) && s.size() > 4) {
    int pct = 0;
    if (setIntOnString(pct, s.substr(4)) && pct >= 0 && pct <= 100) {
      const double v = pct / 100.0;
      return SceneColor{v, v, v};
    }
  }
  return std::nullopt;
}

SceneColor colorOr(const std::string& spec, const SceneColor& fallback) {
  auto c = parseColor(spec);
  return c ? *c : fallback;
}

bool isColor(const std::string& spec) { return parseColor(spec).has_value(); }
