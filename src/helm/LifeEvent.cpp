#include "LifeEvent.h"

#include "MBUtils.h"

std::string LifeEvent::toString() const {
  std::string text = "iter=0,time=" + doubleToString(time, 2) + ", bname=" + behavior +
                     ", btype=" + type + ", event=" + event;
  if (event != "death") text += ", seed=" + seed;
  return text + ",iter=" + uintToString(iteration);
}
