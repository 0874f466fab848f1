# The app class is a library so tests drive it.
add_library(umacview_app STATIC UMACView.cpp)
target_include_directories(umacview_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(umacview_app PUBLIC macview web console moos_appcast PRIVATE project_warnings)

add_executable(uMACView main.cpp)
target_link_libraries(uMACView PRIVATE umacview_app project_warnings)
