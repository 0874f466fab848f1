# The mode machine, the ascent speed profile and the mark detection, a library of their own
# for unit tests.
add_library(periodic_surface_core STATIC SurfaceCycle.cpp AscentProfile.cpp MarkWatcher.cpp)
target_include_directories(periodic_surface_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(periodic_surface_core PUBLIC helm PRIVATE moos_util project_warnings)
moos_behavior(BHV_PeriodicSurface BHV_PeriodicSurface.cpp)
target_link_libraries(BHV_PeriodicSurface PRIVATE periodic_surface_core depth_limit)
