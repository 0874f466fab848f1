# The app class is a library so unit tests drive it through InProcessComms.
add_library(pmissionhash_app STATIC PMissionHash.cpp)
target_include_directories(pmissionhash_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pmissionhash_app PUBLIC mission_control moos_appcast PRIVATE project_warnings)

add_executable(pMissionHash main.cpp)
target_link_libraries(pMissionHash PRIVATE pmissionhash_app project_warnings)
