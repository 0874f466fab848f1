# The app class is a library so unit tests drive it through InProcessComms.
add_library(marineviewer_app STATIC MarineViewer.cpp ViewerCommands.cpp)
target_include_directories(marineviewer_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(marineviewer_app PUBLIC scene render web appcast_view moos_appcast
                      PRIVATE project_warnings)

add_executable(pMarineViewer main.cpp)
target_link_libraries(pMarineViewer PRIVATE marineviewer_app project_warnings)
