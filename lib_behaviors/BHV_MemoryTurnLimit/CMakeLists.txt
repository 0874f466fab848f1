# The heading memory and its average, a library of its own for unit tests.
add_library(heading_history STATIC HeadingHistory.cpp)
target_include_directories(heading_history PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(heading_history PRIVATE project_warnings)
moos_behavior(BHV_MemoryTurnLimit BHV_MemoryTurnLimit.cpp)
target_link_libraries(BHV_MemoryTurnLimit PRIVATE heading_history)
