// Conversions between latitude/longitude and the local metric grid whose origin is the
// mission's LatOrigin/LongOrigin (x = east, y = north), as MOOS's CMOOSGeodesy does them
// (essentials.md §6). The default "UTM" pair projects every point in the origin's UTM zone,
// so coordinates stay continuous across zone edges.
#pragma once

#include <string>

class CMOOSGeodesy {
 public:
  // False (and the converter stays uninitialised) for non-finite values, latitude outside
  // [-80, 84] or longitude outside [-180, 180].
  bool Initialise(double lat, double lon);
  bool IsInitialised() const { return m_initialised; }

  // Note the output order, north then east, as in the original API.
  bool LatLong2LocalUTM(double lat, double lon, double& MetersNorth, double& MetersEast) const;
  bool UTM2LatLong(double dfX, double dfY, double& lat, double& lon) const;

  // The "flat" small-area approximation (essentials §6.4), for builds that turn UTM off.
  bool LatLong2LocalGrid(double lat, double lon, double& MetersNorth, double& MetersEast) const;
  bool LocalGrid2LatLong(double dfEast, double dfNorth, double& lat, double& lon) const;

  double GetOriginLatitude() const { return m_origin_lat; }
  double GetOriginLongitude() const { return m_origin_lon; }
  double GetOriginEasting() const { return m_origin_easting; }
  double GetOriginNorthing() const { return m_origin_northing; }
  int GetUTMZoneNumber() const { return m_zone; }
  // Zone number and latitude band, e.g. "19T"; "" before Initialise.
  std::string GetUTMZone() const;

  // ddmm.mmmm -> decimal degrees.
  static double DMS2DecDeg(double dms);

 private:
  bool m_initialised = false;
  double m_origin_lat = 0;
  double m_origin_lon = 0;
  double m_origin_easting = 0;
  double m_origin_northing = 0;
  int m_zone = 0;
  char m_band = 'Z';
  bool m_south = false;
};

// The UTM zone of a position, with the Norway (32V) and Svalbard (31X..37X) exceptions.
int utmZoneOf(double lat, double lon);
// The latitude band letter C..X, or 'Z' outside 80S..84N.
char utmBandOf(double lat);
