# The logic of the scoping tools, uPokeDB and uXMS, kept free of sockets and terminals so it
# is unit-tested on its own: value text, tables, pokes, the scope model and its report.
add_library(moos_scope STATIC
  ValueText.cpp TextTable.cpp TerminalColor.cpp ServerAddress.cpp
  PokeRequest.cpp PokeCommandLine.cpp PokeReport.cpp
  ColorMap.cpp ScopeSettings.cpp ValueLayout.cpp HistoryLog.cpp ProcessTable.cpp Scope.cpp
  ScopeReport.cpp ConsoleKeys.cpp XMSCommandLine.cpp)
target_include_directories(moos_scope PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(moos_scope PUBLIC moos_wire moos_util PRIVATE project_warnings)
