#include "CourseSpeedCoupling.h"

#include "OF_Coupler.h"

IvPFunction* coupleCourseSpeed(ZAIC_PEAK& crs, ZAIC_PEAK& spd, double crs_pct,
                               std::string& warnings) {
  IvPFunction* crs_ipf = crs.extractIvPFunction();
  IvPFunction* spd_ipf = spd.extractIvPFunction();
  if (!crs_ipf || !spd_ipf) {
    delete crs_ipf;
    delete spd_ipf;
    warnings = crs.getWarnings() + spd.getWarnings();
    return nullptr;
  }
  OF_Coupler coupler;
  return coupler.couple(crs_ipf, spd_ipf, crs_pct, 100 - crs_pct);
}

void setCruiseSpeedPeak(ZAIC_PEAK& spd, double speed) {
  spd.setParams(speed, speed / 2, 1.6, 20, 0, 100);
}

void setTransitCoursePeak(ZAIC_PEAK& crs, double course) {
  crs.setParams(course, 0, 180, 50, 0, 100);
  crs.setValueWrap(true);
}

void setLoiterSpeedPeak(ZAIC_PEAK& spd, double speed, double speed_step) {
  spd.setParams(speed, 0.99 * speed_step, 0, 0, 0, 100);
}

void setLoiterCoursePeak(ZAIC_PEAK& crs, double course) {
  crs.setParams(course, 0, 180, 0, 0, 100);
  crs.setValueWrap(true);
}
