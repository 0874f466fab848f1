# The COLREGS behavior (guide ch. 39) under each name the original's missions use: one class,
# one plugin per name, since the helm finds a behavior by its library's name.
add_library(avdcolregs_core STATIC BHV_AvdColregs.cpp ColregsObjective.cpp)
target_include_directories(avdcolregs_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(avdcolregs_core PUBLIC behavior_common PRIVATE project_warnings)
foreach(name BHV_AvdColregs BHV_AvdColregsV17 BHV_AvdColregsV19 BHV_AvdColregsV22)
  moos_behavior(${name} AvdColregsPlugin.cpp)
  target_link_libraries(${name} PRIVATE avdcolregs_core)
endforeach()
