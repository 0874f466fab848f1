add_library(moos_util STATIC MBUtils.cpp WildcardMatch.cpp MOOSTime.cpp MOOSRandomSeed.cpp)
target_include_directories(moos_util PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(moos_util PRIVATE project_warnings)
