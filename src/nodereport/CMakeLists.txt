# pNodeReporter's logic (users guide ch. 52): node records, riders, report decisions.
add_library(node_report STATIC MissionHashOdometer.cpp NodeRecord.cpp NodeReporter.cpp NodeRider.cpp
                               PlatformReport.cpp)
target_include_directories(node_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(node_report PUBLIC geodesy geometry moos_util PRIVATE project_warnings)
