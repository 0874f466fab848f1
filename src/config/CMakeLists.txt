add_library(moos_config STATIC MissionFile.cpp
  MacroTable.cpp NsplugCondition.cpp NsplugMessages.cpp MacroFile.cpp MissionPreprocessor.cpp
  NsplugCommandLine.cpp NsplugTool.cpp)
target_include_directories(moos_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(moos_config PUBLIC moos_util PRIVATE project_warnings)
set_source_files_properties(NsplugTool.cpp PROPERTIES
  COMPILE_DEFINITIONS "MOOSIVP_VERSION=\"${PROJECT_VERSION}\"")
