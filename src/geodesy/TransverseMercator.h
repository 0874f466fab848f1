// Transverse Mercator on the WGS-84 ellipsoid by Krueger's series to sixth order in n, the
// same family of algorithm as PROJ's extended "utm" projection, so results agree with
// PROJ-built MOOS binaries to well under a millimetre within a zone's width and beyond.
#pragma once

struct TMProjection {
  double central_meridian_deg = 0;
  double k0 = 0.9996;
  double false_easting = 500000.0;
  double false_northing = 0.0;  // 10 000 000 in the southern hemisphere
};

// Angles in radians; easting/northing in metres.
void tmForward(const TMProjection& p, double lat_rad, double lon_rad, double& easting,
               double& northing);
void tmInverse(const TMProjection& p, double easting, double northing, double& lat_rad,
               double& lon_rad);
