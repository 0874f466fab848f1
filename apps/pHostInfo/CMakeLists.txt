# The app class is a library so unit tests drive it through InProcessComms.
add_library(phostinfo_app STATIC PHostInfo.cpp)
target_include_directories(phostinfo_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(phostinfo_app PUBLIC ufield_moos moos_appcast PRIVATE project_warnings)

add_executable(pHostInfo main.cpp)
target_link_libraries(pHostInfo PRIVATE phostinfo_app project_warnings)
