# The MOOS-free core of interval programming: domains, pieces, functions, their string
# form, and the solver.
add_library(ivpcore STATIC
  BruteForceSolver.cpp
  IvPBox.cpp
  IvPDomain.cpp
  IvPDomainCodec.cpp
  IvPFunction.cpp
  IvPFunctionCodec.cpp
  IvPFunctionPackets.cpp
  IvPProblem.cpp
  NumberText.cpp
  PDMap.cpp
  PieceGrid.cpp
  PieceIndex.cpp)
target_include_directories(ivpcore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ivpcore PRIVATE moos_util project_warnings)
