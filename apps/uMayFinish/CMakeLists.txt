# The app class is a library so unit tests drive it through InProcessComms.
add_library(umayfinish_app STATIC UMayFinish.cpp)
target_include_directories(umayfinish_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(umayfinish_app PUBLIC mission_control moos_appcast PRIVATE project_warnings)

add_executable(uMayFinish main.cpp)
target_link_libraries(uMayFinish PRIVATE umayfinish_app project_warnings)
