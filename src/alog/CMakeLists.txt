add_library(alog STATIC
  AlogCatenator.cpp
  AlogClipper.cpp
  AlogEvaluation.cpp
  CollisionTally.cpp
  AlogEntry.cpp
  FilterReport.cpp
  GzipDecoder.cpp
  HelmReporter.cpp
  IterGapAnalyzer.cpp
  KlogFileCache.cpp
  MissionHashReport.cpp
  NodeName.cpp
  AlogFormat.cpp
  AlogGrepper.cpp
  AlogParer.cpp
  AlogReader.cpp
  AlogRemover.cpp
  AlogScanner.cpp
  AlogSorter.cpp
  StableTimeSort.cpp
  AlogSplitter.cpp
  NamePattern.cpp
  NumberFormat.cpp
  OutputBuffer.cpp
  PlusProgress.cpp
  ScanReport.cpp
  ToolCommandLine.cpp
  XYAverager.cpp)
target_include_directories(alog PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# zlib reads .alog.gz (GzipDecoder.cpp only); Boost.Iostreams, which pLogger's writer uses,
# brings it on every supported system.
find_package(ZLIB REQUIRED)
target_link_libraries(alog PUBLIC moos_util logic Threads::Threads PRIVATE ZLIB::ZLIB project_warnings)
