# pShare's logic (routes, requests, routing tables, frames, sequence bookkeeping, the core and
# the in-process transport for tests): no LCM, no Asio, so unit tests link it cheaply.
add_library(moos_share STATIC
  InProcessTransport.cpp
  InputTable.cpp
  LocalAddresses.cpp
  OutputTable.cpp
  SequenceTracker.cpp
  ShareChannel.cpp
  ShareCore.cpp
  ShareFrame.cpp
  ShareRequest.cpp
  ShareRoute.cpp)
target_include_directories(moos_share PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(moos_share PUBLIC moos_wire moos_util PRIVATE project_warnings)

# The network side: LCM (liblcm-dev has no CMake config and its pkg-config file needs glib's
# development files, so the library is found directly) and the Asio tcpq hub.
find_path(LCM_INCLUDE_DIR lcm/lcm.h REQUIRED)
find_library(LCM_LIBRARY lcm REQUIRED)
add_library(moos_share_net STATIC LcmTransport.cpp TcpqHub.cpp)
target_include_directories(moos_share_net PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                          PRIVATE ${LCM_INCLUDE_DIR})
target_link_libraries(moos_share_net PUBLIC moos_share
                                     PRIVATE ${LCM_LIBRARY} Boost::headers Threads::Threads
                                             project_warnings)
