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
