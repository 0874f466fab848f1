# The app class is a library so unit tests drive it through InProcessComms.
add_library(umac_app STATIC UMAC.cpp)
target_include_directories(umac_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(umac_app PUBLIC appcast_view console moos_app PRIVATE project_warnings)

add_executable(uMAC main.cpp)
target_link_libraries(uMAC PRIVATE umac_app moos_scope project_warnings)
