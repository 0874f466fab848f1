# The IvPBuild toolbox: ZAIC tools for one-variable functions, the Reflector for N-variable
# functions approximating an AOF, and the Coupler. Eigen is used only in LinearFit.cpp.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_library(ivpbuild STATIC
  AOF.cpp
  AOF_Gaussian.cpp
  AOF_Linear.cpp
  BuildUtils.cpp
  DomainStrings.cpp
  LinearFit.cpp
  OF_Coupler.cpp
  OF_Reflector.cpp
  OneVarFunction.cpp
  ZAIC_Base.cpp
  ZAIC_HEQ.cpp
  ZAIC_LEQ.cpp
  ZAIC_PEAK.cpp
  ZAIC_Threshold.cpp
  ZAIC_Vector.cpp)
target_include_directories(ivpbuild PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ivpbuild PUBLIC ivpcore PRIVATE Eigen3::Eigen project_warnings)
