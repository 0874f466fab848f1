#include "TransverseMercator.h"

#include <cmath>
#include <numbers>

namespace {
constexpr double kA = 6378137.0;            // WGS-84 semi-major axis
constexpr double kF = 1.0 / 298.257223563;  // WGS-84 flattening

struct Series {
  double e;           // first eccentricity
  double rectifying;  // A: radius of the rectifying sphere
  double alpha[6];
  double beta[6];
};

Series makeSeries() {
  const double n = kF / (2 - kF);
  const double n2 = n * n, n3 = n2 * n, n4 = n3 * n, n5 = n4 * n, n6 = n5 * n;
  Series s{};
  s.e = std::sqrt(kF * (2 - kF));
  s.rectifying = kA / (1 + n) * (1 + n2 / 4 + n4 / 64 + n6 / 256);
  s.alpha[0] =
      n / 2 - 2 * n2 / 3 + 5 * n3 / 16 + 41 * n4 / 180 - 127 * n5 / 288 + 7891 * n6 / 37800;
  s.alpha[1] =
      13 * n2 / 48 - 3 * n3 / 5 + 557 * n4 / 1440 + 281 * n5 / 630 - 1983433 * n6 / 1935360;
  s.alpha[2] = 61 * n3 / 240 - 103 * n4 / 140 + 15061 * n5 / 26880 + 167603 * n6 / 181440;
  s.alpha[3] = 49561 * n4 / 161280 - 179 * n5 / 168 + 6601661 * n6 / 7257600;
  s.alpha[4] = 34729 * n5 / 80640 - 3418889 * n6 / 1995840;
  s.alpha[5] = 212378941 * n6 / 319334400;
  s.beta[0] = n / 2 - 2 * n2 / 3 + 37 * n3 / 96 - n4 / 360 - 81 * n5 / 512 + 96199 * n6 / 604800;
  s.beta[1] = n2 / 48 + n3 / 15 - 437 * n4 / 1440 + 46 * n5 / 105 - 1118711 * n6 / 3870720;
  s.beta[2] = 17 * n3 / 480 - 37 * n4 / 840 - 209 * n5 / 4480 + 5569 * n6 / 90720;
  s.beta[3] = 4397 * n4 / 161280 - 11 * n5 / 504 - 830251 * n6 / 7257600;
  s.beta[4] = 4583 * n5 / 161280 - 108847 * n6 / 3991680;
  s.beta[5] = 20648693 * n6 / 638668800;
  return s;
}

const Series& series() {
  static const Series s = makeSeries();
  return s;
}
}  // namespace

void tmForward(const TMProjection& p, double lat, double lon, double& easting, double& northing) {
  const Series& s = series();
  const double dlon = lon - p.central_meridian_deg * std::numbers::pi / 180.0;
  const double sinlat = std::sin(lat);
  // Conformal latitude, through its tangent.
  const double t = std::sinh(std::atanh(sinlat) - s.e * std::atanh(s.e * sinlat));
  const double xi_p = std::atan2(t, std::cos(dlon));
  const double eta_p = std::atanh(std::sin(dlon) / std::sqrt(1 + t * t));
  double xi = xi_p;
  double eta = eta_p;
  for (int j = 1; j <= 6; ++j) {
    xi += s.alpha[j - 1] * std::sin(2 * j * xi_p) * std::cosh(2 * j * eta_p);
    eta += s.alpha[j - 1] * std::cos(2 * j * xi_p) * std::sinh(2 * j * eta_p);
  }
  easting = p.false_easting + p.k0 * s.rectifying * eta;
  northing = p.false_northing + p.k0 * s.rectifying * xi;
}

void tmInverse(const TMProjection& p, double easting, double northing, double& lat, double& lon) {
  const Series& s = series();
  const double xi = (northing - p.false_northing) / (p.k0 * s.rectifying);
  const double eta = (easting - p.false_easting) / (p.k0 * s.rectifying);
  double xi_p = xi;
  double eta_p = eta;
  for (int j = 1; j <= 6; ++j) {
    xi_p -= s.beta[j - 1] * std::sin(2 * j * xi) * std::cosh(2 * j * eta);
    eta_p -= s.beta[j - 1] * std::cos(2 * j * xi) * std::sinh(2 * j * eta);
  }
  const double chi = std::asin(std::sin(xi_p) / std::cosh(eta_p));
  lon = p.central_meridian_deg * std::numbers::pi / 180.0 +
        std::atan2(std::sinh(eta_p), std::cos(xi_p));
  // Geodetic from conformal latitude by fixed-point iteration; converges in a few steps.
  double phi = chi;
  for (int i = 0; i < 20; ++i) {
    const double es = s.e * std::sin(phi);
    const double next = 2 * std::atan(std::pow((1 + es) / (1 - es), s.e / 2) *
                                      std::tan(std::numbers::pi / 4 + chi / 2)) -
                        std::numbers::pi / 2;
    if (std::fabs(next - phi) < 1e-15) {
      phi = next;
      break;
    }
    phi = next;
  }
  lat = phi;
}
