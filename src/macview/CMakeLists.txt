# uMACView's model for its page (users guide 90.2): the appcast tree of uMAC (src/appcastview)
# and the panes as the viewer page draws them.
add_library(macview STATIC MacViewPanes.cpp)
target_include_directories(macview PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(macview PUBLIC appcast_view moos_appcast scene PRIVATE project_warnings)
