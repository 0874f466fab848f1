# alogview's logic (docs/alogview.md): logs indexed as they are read, the scene at any time
# through the one scene model (src/scene), the helm's state, its IvP functions and variable
# histories through time, the command line, and the replay served as the viewer page.
add_library(alogview_lib STATIC AlogFileIndex.cpp AlogView.cpp AlogViewOptions.cpp HelmTimeline.cpp
                                IpfTimeline.cpp RegionInfo.cpp ReplayLogs.cpp SceneReplay.cpp
                                VariableHistory.cpp)
target_include_directories(alogview_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(alogview_lib PUBLIC alog scene render web helmscope ivpcore moos_util
                      PRIVATE project_warnings)
