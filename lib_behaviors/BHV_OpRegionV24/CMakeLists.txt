# The polygon buffers and the recovery heading utility, a library of their own for unit
# tests.
add_library(opregion_core STATIC ConvexBuffer.cpp RecoveryHeadings.cpp)
target_include_directories(opregion_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(opregion_core PUBLIC geometry PRIVATE project_warnings)
moos_behavior(BHV_OpRegionV24 BHV_OpRegionV24.cpp)
target_link_libraries(BHV_OpRegionV24 PRIVATE opregion_core geometry)
