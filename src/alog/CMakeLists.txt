add_library(alog STATIC
  AlogCatenator.cpp
  AlogClipper.cpp
  AlogEvaluation.cpp
  CollisionTally.cpp
  AlogEntry.cpp
  FilterReport.cpp
  HelmReporter.cpp
  IterGapAnalyzer.cpp
  KlogFileCache.cpp
  MissionHashReport.cpp
  AlogFormat.cpp
  AlogGrepper.cpp
  AlogParer.cpp
  AlogReader.cpp
  AlogRemover.cpp
  AlogScanner.cpp
  AlogSorter.cpp
  AlogSplitter.cpp
  NamePattern.cpp
  NumberFormat.cpp
  OutputBuffer.cpp
  ScanReport.cpp
  ToolCommandLine.cpp
  XYAverager.cpp)
target_include_directories(alog PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(alog PUBLIC moos_util logic Threads::Threads PRIVATE project_warnings)
