#include "GeoImage.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "MBUtils.h"
#include "TiffReader.h"

namespace fs = std::filesystem;

std::optional<GeoImageInfo> parseGeoImageInfo(const std::string& text, std::string* why) {
  GeoImageInfo info;
  int found = 0;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (auto c = line.find("//"); c != std::string::npos) line.erase(c);
    line = stripBlankEnds(line);
    if (line.empty()) continue;
    std::string key = tolower(stripBlankEnds(biteString(line, '=')));
    double v = 0;
    if (!setDoubleOnString(v, stripBlankEnds(line))) {
      if (why) *why = "not a number: " + key + " = " + line;
      return std::nullopt;
    }
    if (key == "lat_north")
      info.lat_north = v, found |= 1;
    else if (key == "lat_south")
      info.lat_south = v, found |= 2;
    else if (key == "lon_west")
      info.lon_west = v, found |= 4;
    else if (key == "lon_east")
      info.lon_east = v, found |= 8;
    else if (key == "datum_lat")
      info.datum_lat = v;
    else if (key == "datum_lon")
      info.datum_lon = v;
  }
  if (found != 15) {
    if (why) *why = "lat_north, lat_south, lon_west and lon_east are all needed";
    return std::nullopt;
  }
  return info;
}

bool GeoImage::place(const CMOOSGeodesy& datum) {
  double n1 = 0, e1 = 0, n2 = 0, e2 = 0;
  if (!datum.IsInitialised() || !datum.LatLong2LocalUTM(info.lat_north, info.lon_west, n1, e1) ||
      !datum.LatLong2LocalUTM(info.lat_south, info.lon_east, n2, e2))
    return false;
  x_west = e1, y_north = n1, x_east = e2, y_south = n2;
  return x_east > x_west && y_north > y_south;
}

std::optional<std::string> findGeoImage(const std::string& name, const std::string& mission_dir,
                                        std::vector<std::string>* tried) {
  std::vector<fs::path> dirs;
  const fs::path p(name);
  if (p.is_absolute()) {
    dirs.push_back(p.parent_path());
  } else {
    dirs.push_back(fs::path(mission_dir.empty() ? "." : mission_dir) / p.parent_path());
    if (const char* env = std::getenv("IVP_IMAGE_DIRS"))
      for (const std::string& d : parseString(env, ':'))
        if (!d.empty()) dirs.push_back(fs::path(d) / p.parent_path());
    dirs.push_back(fs::path(".") / p.parent_path());
  }
  for (const fs::path& d : dirs) {
    if (tried) tried->push_back(d.string());
    const fs::path tif = d / p.filename();
    std::error_code ec;
    if (fs::is_regular_file(tif, ec) &&
        fs::is_regular_file(fs::path(tif).replace_extension(".info"), ec))
      return tif.string();
  }
  return std::nullopt;
}

std::optional<GeoImage> loadGeoImage(const std::string& tif_path, const CMOOSGeodesy& datum,
                                     std::string* why) {
  GeoImage g;
  g.tif_path = tif_path;
  g.info_path = fs::path(tif_path).replace_extension(".info").string();
  std::ifstream in(g.info_path);
  if (!in) {
    if (why) *why = "cannot open " + g.info_path;
    return std::nullopt;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  auto info = parseGeoImageInfo(ss.str(), why);
  if (!info) return std::nullopt;
  g.info = *info;
  auto img = readTiffFile(tif_path, why);
  if (!img) return std::nullopt;
  g.image = std::move(*img);
  if (!g.place(datum)) {
    if (why) *why = "the image bounds do not place around the datum";
    return std::nullopt;
  }
  return g;
}
