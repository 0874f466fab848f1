add_library(antler STATIC AntlerCommandLine.cpp MissionOverloads.cpp RunLine.cpp
  AntlerConfig.cpp ChildCommand.cpp ProgramLocator.cpp DistributedAntler.cpp)
target_include_directories(antler PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(antler PUBLIC moos_config moos_util PRIVATE project_warnings)

# One copy of Boost.Process v2's compiled sources for every program that starts processes;
# guarded so a second definition elsewhere in the tree does not clash.
if(NOT TARGET boost_process_v2)
  add_library(boost_process_v2 STATIC BoostProcessV2.cpp)
  target_compile_definitions(boost_process_v2 PUBLIC BOOST_PROCESS_V2_SEPARATE_COMPILATION)
  target_link_libraries(boost_process_v2 PUBLIC Boost::headers Boost::filesystem Threads::Threads)
endif()
