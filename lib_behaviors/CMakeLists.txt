# Each behavior is a plugin, libBHV_<Name>.so, loaded by the helm exactly as third-party
# behaviors are. They land in one folder that the helm searches by default.
add_library(behavior_common STATIC common/ConstantValueBehavior.cpp)
target_include_directories(behavior_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(behavior_common PUBLIC helm ivpbuild PRIVATE project_warnings)

# moos_behavior(<BHV_Name> <sources...>)
function(moos_behavior name)
  add_library(${name} MODULE ${ARGN})
  target_link_libraries(${name} PRIVATE behavior_common helm ivpbuild project_warnings)
  set_target_properties(${name} PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${MOOSIVP_BEHAVIOR_OUTPUT_DIR})
endfunction()

moos_behavior(BHV_ConstantHeading BHV_ConstantHeading/BHV_ConstantHeading.cpp)
moos_behavior(BHV_ConstantSpeed BHV_ConstantSpeed/BHV_ConstantSpeed.cpp)
moos_behavior(BHV_ConstantDepth BHV_ConstantDepth/BHV_ConstantDepth.cpp)
moos_behavior(BHV_Timer BHV_Timer/BHV_Timer.cpp)

# The waypoint sequencing and track-line geometry, a library of their own for unit tests.
add_library(waypoint_core STATIC BHV_Waypoint/WaypointEngine.cpp BHV_Waypoint/TrackLine.cpp)
target_include_directories(waypoint_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/BHV_Waypoint)
target_link_libraries(waypoint_core PUBLIC geometry PRIVATE project_warnings)
moos_behavior(BHV_Waypoint BHV_Waypoint/BHV_Waypoint.cpp)
target_link_libraries(BHV_Waypoint PRIVATE waypoint_core geometry)

add_custom_target(behaviors DEPENDS BHV_ConstantHeading BHV_ConstantSpeed BHV_ConstantDepth
                                    BHV_Timer BHV_Waypoint)
