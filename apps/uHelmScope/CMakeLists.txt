# The app class is a library so unit tests drive it through InProcessComms.
add_library(uhelmscope_app STATIC UHelmScope.cpp)
target_include_directories(uhelmscope_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uhelmscope_app PUBLIC helmscope console moos_appcast PRIVATE project_warnings)

add_executable(uHelmScope main.cpp)
target_link_libraries(uHelmScope PRIVATE uhelmscope_app project_warnings)
