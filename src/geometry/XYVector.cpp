#include "XYVector.h"

#include <cmath>

#include "AngleUtils.h"
#include "GeomUtils.h"
#include "MBUtils.h"

XYVector::XYVector(double x, double y, double ang, double mag) {
  set_position(x, y);
  set_vector(ang, mag);
}

void XYVector::set_position(double x, double y) {
  m_x = x;
  m_y = y;
  m_valid = true;
}

void XYVector::set_vector(double ang, double mag) {
  // A negative magnitude is the same vector pointing the other way.
  if (mag < 0) {
    mag = -mag;
    ang += 180;
  }
  m_ang = angle360(ang);
  m_mag = mag;
}

void XYVector::set_vector_xy(double xdot, double ydot) {
  m_mag = std::hypot(xdot, ydot);
  m_ang = relAng(0, 0, xdot, ydot);
}

void XYVector::augment(double ang, double mag) {
  double rang = 0;
  double rmag = 0;
  addVectors(m_ang, m_mag, ang, mag, rang, rmag);
  m_ang = rang;
  m_mag = rmag;
}

void XYVector::scale(double factor) { set_vector(m_ang, m_mag * factor); }

double XYVector::xdot() const { return std::sin(degToRadians(m_ang)) * m_mag; }
double XYVector::ydot() const { return std::cos(degToRadians(m_ang)) * m_mag; }

std::string XYVector::get_spec(int precision) const {
  std::string s = "x=" + doubleToStringX(m_x, precision) + ",y=" + doubleToStringX(m_y, precision) +
                  ",ang=" + doubleToStringX(m_ang, precision) +
                  ",mag=" + doubleToStringX(m_mag, precision);
  s += get_spec_common();
  if (m_head_size >= 0) s += ",head_size=" + doubleToStringX(m_head_size, precision);
  return s;
}
