# One scene model (docs/scene-and-rendering.md): vehicles from node reports with their trails
# and stale rules, the VIEW_* shapes with their label/active/duration rules, the viewer's
# drawing settings, the scene as drawing primitives and as a JSON stream for the page. Fed
# by pMarineViewer's mail (and by an alog later); drawn by src/render and the page.
add_library(scene STATIC ChangeLog.cpp DrawList.cpp GeoShapes.cpp Scene.cpp SceneColor.cpp
                         SceneDrawing.cpp SceneSettings.cpp SceneStream.cpp SceneView.cpp VehicleShapes.cpp
                         XYRangePulse.cpp ScenePageJson.cpp)
target_include_directories(scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(scene PUBLIC geometry geodesy node_report searchgrid moos_util
                      PRIVATE project_warnings)
