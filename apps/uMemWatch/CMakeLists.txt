# The app class is a library so unit tests drive it through InProcessComms.
add_library(umemwatch_app STATIC UMemWatch.cpp)
target_include_directories(umemwatch_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(umemwatch_app PUBLIC memwatch moos_appcast PRIVATE project_warnings)

add_executable(uMemWatch main.cpp)
target_link_libraries(uMemWatch PRIVATE umemwatch_app project_warnings)
