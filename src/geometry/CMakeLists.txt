# Geometry objects of users guide ch. 71 (points, seglists, polygons, circles, vectors,
# markers, seglrs), their string formats, and the plane geometry behaviors use.
add_library(geometry STATIC
  AngleUtils.cpp
  ConvexHull.cpp
  CPA.cpp
  GeomUtils.cpp
  RelativeMotion.cpp
  ShapePatterns.cpp
  SnapValue.cpp
  SpecPairs.cpp
  XYCircle.cpp
  XYCommsPulse.cpp
  XYFormatUtilsMisc.cpp
  XYFormatUtilsPoint.cpp
  XYFormatUtilsPoly.cpp
  XYFormatUtilsSegList.cpp
  XYMarker.cpp
  XYObject.cpp
  XYPoint.cpp
  XYPolygon.cpp
  XYSegList.cpp
  XYSeglr.cpp
  XYVector.cpp)
target_include_directories(geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(geometry PUBLIC moos_util PRIVATE project_warnings)
