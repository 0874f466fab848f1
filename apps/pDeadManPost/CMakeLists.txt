# The app class is a library so unit tests drive it through InProcessComms.
add_library(pdeadmanpost_app STATIC PDeadManPost.cpp)
target_include_directories(pdeadmanpost_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pdeadmanpost_app PUBLIC deadman mission_control moos_appcast
                      PRIVATE project_warnings)

add_executable(pDeadManPost main.cpp)
target_link_libraries(pDeadManPost PRIVATE pdeadmanpost_app project_warnings)
