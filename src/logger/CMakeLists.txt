# pLogger's logic without the MOOS side: log requests, wildcard selection, folder naming,
# record formatting, the session's files and the background writer (gzip via Boost.Iostreams,
# in GzipMember.cpp only).
add_library(moos_logger STATIC
  BackgroundWriter.cpp
  GzipMember.cpp
  LogFolder.cpp
  LogFolderName.cpp
  LogRecordFormatter.cpp
  LogRequest.cpp
  LogSession.cpp
  SyncLogTable.cpp
  WildcardSelector.cpp
  YlogFormat.cpp)
target_include_directories(moos_logger PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(moos_logger PUBLIC alog moos_wire moos_util
                                  PRIVATE Threads::Threads Boost::iostreams project_warnings)
