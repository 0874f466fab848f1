# Lat/lon <-> local grid around LatOrigin/LongOrigin (essentials.md §6).
add_library(geodesy STATIC MOOSGeodesy.cpp TransverseMercator.cpp)
target_include_directories(geodesy PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(geodesy PRIVATE project_warnings)
