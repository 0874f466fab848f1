add_library(alog STATIC
  AlogClipper.cpp
  AlogEntry.cpp
  AlogFormat.cpp
  AlogGrepper.cpp
  AlogReader.cpp
  AlogScanner.cpp
  NamePattern.cpp
  NumberFormat.cpp
  OutputBuffer.cpp
  ScanReport.cpp
  ToolCommandLine.cpp)
target_include_directories(alog PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(alog PUBLIC moos_util PRIVATE project_warnings)
