#include "MOOSGeodesy.h"

#include <cmath>

#include "TransverseMercator.h"

namespace {
// MOOS converts degrees with pi truncated to 3.14159265 (essentials §6.1). Doing the same
// keeps absolute UTM values identical to the shipped binaries; local results do not care.
constexpr double kMOOSPi = 3.14159265;
constexpr double kDegToRad = kMOOSPi / 180.0;

TMProjection projectionFor(int zone, bool south) {
  TMProjection p;
  p.central_meridian_deg = 6.0 * zone - 183.0;
  p.false_northing = south ? 10000000.0 : 0.0;
  return p;
}

// Flat-grid earth radius at a latitude, from integer-metre axes (essentials §6.4).
double flatRadius(double lat_rad) {
  constexpr double a = 6378137.0;
  constexpr double b = 6356752.0;
  const double t2 = std::tan(lat_rad) * std::tan(lat_rad);
  return b * std::sqrt(1 + t2) / std::sqrt(b * b / (a * a) + t2);
}
}  // namespace

int utmZoneOf(double lat, double lon) {
  int zone = static_cast<int>(std::floor((lon + 180.0) / 6.0)) + 1;
  if (zone > 60) zone = 60;  // lon == 180
  if (zone < 1) zone = 1;
  if (lat >= 56.0 && lat < 64.0 && lon >= 3.0 && lon < 12.0) zone = 32;
  if (lat >= 72.0 && lat < 84.0) {
    if (lon >= 0.0 && lon < 9.0)
      zone = 31;
    else if (lon >= 9.0 && lon < 21.0)
      zone = 33;
    else if (lon >= 21.0 && lon < 33.0)
      zone = 35;
    else if (lon >= 33.0 && lon < 42.0)
      zone = 37;
  }
  return zone;
}

char utmBandOf(double lat) {
  if (lat < -80.0 || lat > 84.0) return 'Z';
  if (lat >= 72.0) return 'X';  // band X spans 12 degrees
  static const char* bands = "CDEFGHJKLMNPQRSTUVWX";
  const int i = static_cast<int>(std::floor((lat + 80.0) / 8.0));
  return bands[i];
}

bool CMOOSGeodesy::Initialise(double lat, double lon) {
  if (!std::isfinite(lat) || !std::isfinite(lon) || lat < -80.0 || lat > 84.0 || lon < -180.0 ||
      lon > 180.0)
    return false;
  m_origin_lat = lat;
  m_origin_lon = lon;
  m_zone = utmZoneOf(lat, lon);
  m_band = utmBandOf(lat);
  m_south = lat < 0;
  tmForward(projectionFor(m_zone, m_south), lat * kDegToRad, lon * kDegToRad, m_origin_easting,
            m_origin_northing);
  m_initialised = true;
  return true;
}

std::string CMOOSGeodesy::GetUTMZone() const {
  if (!m_initialised) return "";
  return std::to_string(m_zone) + m_band;
}

bool CMOOSGeodesy::LatLong2LocalUTM(double lat, double lon, double& MetersNorth,
                                    double& MetersEast) const {
  if (!m_initialised || !std::isfinite(lat) || !std::isfinite(lon)) return false;
  double e = 0;
  double n = 0;
  tmForward(projectionFor(m_zone, m_south), lat * kDegToRad, lon * kDegToRad, e, n);
  MetersNorth = n - m_origin_northing;
  MetersEast = e - m_origin_easting;
  return true;
}

bool CMOOSGeodesy::UTM2LatLong(double dfX, double dfY, double& lat, double& lon) const {
  if (!m_initialised || !std::isfinite(dfX) || !std::isfinite(dfY)) return false;
  double lat_rad = 0;
  double lon_rad = 0;
  tmInverse(projectionFor(m_zone, m_south), dfX + m_origin_easting, dfY + m_origin_northing,
            lat_rad, lon_rad);
  lat = lat_rad / kDegToRad;
  lon = lon_rad / kDegToRad;
  return std::isfinite(lat) && std::isfinite(lon);
}

bool CMOOSGeodesy::LatLong2LocalGrid(double lat, double lon, double& MetersNorth,
                                     double& MetersEast) const {
  if (!m_initialised || !std::isfinite(lat) || !std::isfinite(lon)) return false;
  const double phi = lat * kDegToRad;
  const double r = flatRadius(phi);
  MetersEast = r * std::sin((lon - m_origin_lon) * kDegToRad) * std::cos(phi);
  MetersNorth = r * std::sin((lat - m_origin_lat) * kDegToRad);
  return true;
}

bool CMOOSGeodesy::LocalGrid2LatLong(double dfEast, double dfNorth, double& lat,
                                     double& lon) const {
  if (!m_initialised) return false;
  const double phi0 = m_origin_lat * kDegToRad;
  const double r0 = flatRadius(phi0);
  const double dlat = std::asin(dfNorth / r0);
  const double dlon = std::asin(dfEast / (r0 * std::cos(phi0)));
  lat = m_origin_lat + dlat / kDegToRad;
  lon = m_origin_lon + dlon / kDegToRad;
  if (!std::isfinite(lat) || !std::isfinite(lon)) {
    lat = 0;
    lon = 0;
    return false;
  }
  return true;
}

double CMOOSGeodesy::DMS2DecDeg(double dms) {
  const double degrees = std::trunc(dms / 100.0);
  const double minutes = dms - degrees * 100.0;
  return degrees + minutes / 60.0;
}
