# The app class is a library so unit tests drive it through InProcessComms.
add_library(ufldcollobdetect_app STATIC UFldCollObDetect.cpp)
target_include_directories(ufldcollobdetect_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ufldcollobdetect_app PUBLIC obstacles ufield_moos moos_appcast
                      PRIVATE project_warnings)

add_executable(uFldCollObDetect main.cpp)
target_link_libraries(uFldCollObDetect PRIVATE ufldcollobdetect_app project_warnings)
