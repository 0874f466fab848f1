# pSearchGrid's logic (users guide ch. 60): the convex grid of cells over a polygon with its
# cell variables and string form (VIEW_GRID), and the track-history counts kept in it.
# apps/pSearchGrid wires it to MOOS.
add_library(searchgrid STATIC SearchGrid.cpp XYConvexGrid.cpp XYFormatUtilsConvexGrid.cpp)
target_include_directories(searchgrid PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(searchgrid PUBLIC geometry node_report moos_util PRIVATE project_warnings)
