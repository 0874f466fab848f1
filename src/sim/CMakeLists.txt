# uSimMarineV22's vehicle model (users guide ch. 54): thrust map, propagation, drift,
# wormholes. The app in apps/uSimMarineV22 only wires it to MOOS.
add_library(marine_sim STATIC ExternalDrift.cpp MarineSimModel.cpp ThrustMap.cpp VehicleState.cpp
                              Wormhole.cpp)
target_include_directories(marine_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(marine_sim PUBLIC geometry moos_util PRIVATE project_warnings)
