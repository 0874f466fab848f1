# The app class is a library so unit tests drive it through InProcessComms.
add_library(uloadwatch_app STATIC ULoadWatch.cpp)
target_include_directories(uloadwatch_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uloadwatch_app PUBLIC loadwatch moos_appcast PRIVATE project_warnings)

add_executable(uLoadWatch main.cpp)
target_link_libraries(uLoadWatch PRIVATE uloadwatch_app project_warnings)
