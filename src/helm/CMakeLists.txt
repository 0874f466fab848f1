# The IvP helm without sockets: info buffer, .bhv reader, modes, the behavior SDK base
# class, plugin loading and the iteration engine. Static and position-independent, so a
# behavior plugin links its own copy of the SDK and stays loadable on its own.
add_library(helm STATIC
  BehaviorFileReader.cpp
  BehaviorLibraryLoader.cpp
  BehaviorRegistry.cpp
  DuplicationFilter.cpp
  HelmDomainLine.cpp
  HelmEngine.cpp
  HelmReport.cpp
  HelmSummary.cpp
  InfoBuffer.cpp
  IvPBehavior.cpp
  LifeEvent.cpp
  ModeSet.cpp
  VarDataPair.cpp
  VisualHints.cpp)
target_include_directories(helm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(helm PUBLIC logic ivpbuild ivpcore geometry moos_util Boost::headers ${CMAKE_DL_LIBS}
                           PRIVATE project_warnings)
# Where this build tree puts its own behavior plugins (lib_behaviors/).
set(MOOSIVP_BEHAVIOR_OUTPUT_DIR ${CMAKE_BINARY_DIR}/lib/behaviors CACHE INTERNAL "")
target_compile_definitions(helm PRIVATE
  MOOSIVP_BUILD_BEHAVIOR_DIR="${MOOSIVP_BEHAVIOR_OUTPUT_DIR}")
add_subdirectory(sdk)
