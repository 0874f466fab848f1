# The app class is a library so unit tests drive it through InProcessComms.
add_library(ufldobstaclesim_app STATIC UFldObstacleSim.cpp)
target_include_directories(ufldobstaclesim_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ufldobstaclesim_app PUBLIC obstacles ufield_moos moos_appcast
                      PRIVATE project_warnings)

add_executable(uFldObstacleSim main.cpp)
target_link_libraries(uFldObstacleSim PRIVATE ufldobstaclesim_app project_warnings)
