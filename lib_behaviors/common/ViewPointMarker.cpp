#include "ViewPointMarker.h"

XYPoint viewPointMarker(XYPoint point, const std::string& vname, const std::string& what,
                        const std::string& type, const std::string& source, bool active) {
  point.set_label(vname + "'s " + what);
  point.set_type(type);
  point.set_source(source);
  point.set_active(active);
  return point;
}
