# The app class is a library so unit tests drive it through InProcessComms.
add_library(psearchgrid_app STATIC PSearchGrid.cpp)
target_include_directories(psearchgrid_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(psearchgrid_app PUBLIC searchgrid moos_appcast PRIVATE project_warnings)

add_executable(pSearchGrid main.cpp)
target_link_libraries(pSearchGrid PRIVATE psearchgrid_app project_warnings)
