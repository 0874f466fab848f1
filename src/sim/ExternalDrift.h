// The external drift applied to the simulated vehicle (users guide 54.7): set as x/y
// components or as a (direction, magnitude) vector, then scaled or added to by mail.
#pragma once

#include <string>

class ExternalDrift {
 public:
  void setX(double x) { m_x = x; }
  void setY(double y) { m_y = y; }
  void setVector(double ang, double mag);
  void addVector(double ang, double mag);
  void multiply(double factor);
  // "heading, magnitude" as in drift_vector / DRIFT_VECTOR / DRIFT_VECTOR_ADD; false if bad.
  bool setVectorFromString(const std::string& s);
  bool addVectorFromString(const std::string& s);

  double x() const { return m_x; }
  double y() const { return m_y; }
  double ang() const;
  double mag() const;
  // USM_DRIFT_SUMMARY: "ang=90, mag=1.5, xmag=1.5, ymag=0" (the guide's xmag=90 is a slip).
  std::string summary() const;

 private:
  double m_x = 0;
  double m_y = 0;
};
