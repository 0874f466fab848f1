# The app class is a library so unit tests drive it through InProcessComms.
add_library(pobstaclemgr_app STATIC ObstacleMgr.cpp)
target_include_directories(pobstaclemgr_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pobstaclemgr_app PUBLIC obstacles ufield_moos moos_appcast
                      PRIVATE project_warnings)

add_executable(pObstacleMgr main.cpp)
target_link_libraries(pObstacleMgr PRIVATE pobstaclemgr_app project_warnings)
