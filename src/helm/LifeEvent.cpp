#include "LifeEvent.h"

#include "MBUtils.h"

std::string LifeEvent::toString() const {
  return "time=" + doubleToString(time, 2) + ", iter=" + uintToString(iteration) +
         ", bname=" + behavior + ", btype=" + type + ", event=" + event + ", seed=" + seed;
}
