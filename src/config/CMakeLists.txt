add_library(moos_config STATIC MissionFile.cpp)
target_include_directories(moos_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(moos_config PUBLIC moos_util PRIVATE project_warnings)
