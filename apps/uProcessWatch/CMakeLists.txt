# The app class is a library so unit tests drive it through InProcessComms.
add_library(uprocesswatch_app STATIC UProcessWatch.cpp)
target_include_directories(uprocesswatch_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uprocesswatch_app PUBLIC procwatch antler moos_appcast
                      PRIVATE project_warnings)

add_executable(uProcessWatch main.cpp)
target_link_libraries(uProcessWatch PRIVATE uprocesswatch_app project_warnings)
