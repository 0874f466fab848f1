# Headless mission control (users guide ch. 65-67, 69): the pieces pAutoPoke, pMissionEval,
# pMissionHash and uMayFinish share, kept free of MOOS so they are unit-tested directly.
add_library(mission_control STATIC
  DBRWSummary.cpp
  MacroExpander.cpp
  MissionFlag.cpp
  MissionHash.cpp
  ResultReport.cpp
  WebOption.cpp)
target_include_directories(mission_control PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mission_control PUBLIC logic moos_util PRIVATE project_warnings)
