# The app class is a library so unit tests drive it through InProcessComms.
add_library(pnodereporter_app STATIC PNodeReporter.cpp)
target_include_directories(pnodereporter_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pnodereporter_app PUBLIC node_report moos_appcast PRIVATE project_warnings)

add_executable(pNodeReporter main.cpp)
target_link_libraries(pNodeReporter PRIVATE pnodereporter_app project_warnings)
