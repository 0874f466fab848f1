# The MOOSDB: its socket-free core (moos_db_core, unit-tested directly) and the Boost.Asio
# server around it (moos_db_server, the only place Asio is compiled for the DB).
add_library(moos_db_core STATIC
  ByteSize.cpp ClientOutbox.cpp DBCore.cpp DBLockStep.cpp PacketDecoder.cpp DBReports.cpp ResponsePolicy.cpp
  TimingStats.cpp)
target_include_directories(moos_db_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(moos_db_core PUBLIC moos_wire moos_lockstep moos_util PRIVATE project_warnings)

add_library(moos_db_server STATIC DBServer.cpp)
target_include_directories(moos_db_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(moos_db_server PUBLIC moos_db_core PRIVATE Boost::headers Threads::Threads
                                                                 project_warnings)
