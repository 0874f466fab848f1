// A background image and where it lies (users guide 46.2, Listing 45.47): the `.tif` beside
// an `.info` file of `key = value` lines (// comments, blank lines, any order) giving
// lat_north, lat_south, lon_west and lon_east (mandatory) and datum_lat/datum_lon. The
// viewer places it in local coordinates through the mission's own datum, as the original
// does; the `.info` datum is for tools without a mission file.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "Image.h"
#include "MOOSGeodesy.h"

struct GeoImageInfo {
  double lat_north = 0, lat_south = 0, lon_west = 0, lon_east = 0;
  std::optional<double> datum_lat, datum_lon;
};

// Nothing (with `why`) when a mandatory line is missing or a value is no number.
std::optional<GeoImageInfo> parseGeoImageInfo(const std::string& text, std::string* why = nullptr);

struct GeoImage {
  std::string tif_path, info_path;
  GeoImageInfo info;
  Image image;
  // Local bounds (metres) once placed.
  double x_west = 0, x_east = 0, y_south = 0, y_north = 0;
  bool place(const CMOOSGeodesy& datum);
};

// Where the original looks for `name` and its .info (46.6): as given (absolute or relative
// to `mission_dir`), each folder of IVP_IMAGE_DIRS, then the working folder. Returns the
// .tif path found, with the folders tried in `tried`.
std::optional<std::string> findGeoImage(const std::string& name, const std::string& mission_dir,
                                        std::vector<std::string>* tried = nullptr);
// Reads and places the image; nothing (with `why`) on any failure.
std::optional<GeoImage> loadGeoImage(const std::string& tif_path, const CMOOSGeodesy& datum,
                                     std::string* why = nullptr);
