# alogcompare: two runs of a mission side by side (docs/alogcompare.md).
add_library(alog_compare STATIC MissionEvents.cpp RunComparison.cpp RunLog.cpp TrackDeviation.cpp
            ValueTolerance.cpp)
target_include_directories(alog_compare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(alog_compare PUBLIC alog moos_util PRIVATE project_warnings)
