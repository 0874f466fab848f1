#include "HeadingSpeedFunction.h"

#include "CourseSpeedCoupling.h"
#include "ZAIC_PEAK.h"

IvPFunction* headingSpeedFunction(const IvPDomain& domain, double heading, double speed,
                                  std::string& warnings, double course_pct) {
  ZAIC_PEAK crs(domain, "course");
  setTransitCoursePeak(crs, heading);
  ZAIC_PEAK spd(domain, "speed");
  setCruiseSpeedPeak(spd, speed);
  return coupleCourseSpeed(crs, spd, course_pct, warnings);
}
