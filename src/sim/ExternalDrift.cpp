#include "ExternalDrift.h"

#include <cmath>

#include "AngleUtils.h"
#include "GeomUtils.h"
#include "MBUtils.h"

namespace {
bool parseAngMag(const std::string& s, double& ang, double& mag) {
  std::string rest = stripQuotes(stripBlankEnds(s));
  const std::string a = biteStringX(rest, ',');
  return setDoubleOnString(ang, a) && setDoubleOnString(mag, rest);
}
}  // namespace

void ExternalDrift::setVector(double ang, double mag) {
  m_x = 0;
  m_y = 0;
  projectPoint(ang, mag, 0, 0, m_x, m_y);
}

void ExternalDrift::addVector(double ang, double mag) {
  double dx = 0;
  double dy = 0;
  projectPoint(ang, mag, 0, 0, dx, dy);
  m_x += dx;
  m_y += dy;
}

void ExternalDrift::multiply(double factor) {
  if (!std::isfinite(factor)) return;
  m_x *= factor;
  m_y *= factor;
}

bool ExternalDrift::setVectorFromString(const std::string& s) {
  double ang = 0;
  double mag = 0;
  if (!parseAngMag(s, ang, mag)) return false;
  setVector(ang, mag);
  return true;
}

bool ExternalDrift::addVectorFromString(const std::string& s) {
  double ang = 0;
  double mag = 0;
  if (!parseAngMag(s, ang, mag)) return false;
  addVector(ang, mag);
  return true;
}

double ExternalDrift::ang() const { return relAng(0, 0, m_x, m_y); }
double ExternalDrift::mag() const { return std::hypot(m_x, m_y); }

std::string ExternalDrift::summary() const {
  return "ang=" + doubleToStringX(ang(), 2) + ", mag=" + doubleToStringX(mag(), 2) +
         ", xmag=" + doubleToStringX(m_x, 2) + ", ymag=" + doubleToStringX(m_y, 2);
}
