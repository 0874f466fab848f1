# The behavior SDK as a package: one static archive (the helm, logic, IvPBuild, IvP core,
# geometry and util objects, all position-independent) plus their headers, found by out-of-tree
# behavior projects with find_package(IvPHelm CONFIG REQUIRED) and linked as
# IvPHelm::IvPHelm. Works from this build tree (-DIvPHelm_DIR=<build>) and from an install
# prefix (cmake --install <build> --component ivphelm_sdk --prefix <dir>).
add_library(ivphelm_sdk STATIC
  $<TARGET_OBJECTS:helm> $<TARGET_OBJECTS:logic> $<TARGET_OBJECTS:ivpbuild>
  $<TARGET_OBJECTS:ivpcore> $<TARGET_OBJECTS:geometry> $<TARGET_OBJECTS:moos_util>)
set_target_properties(ivphelm_sdk PROPERTIES LINKER_LANGUAGE CXX OUTPUT_NAME ivphelm)

set(IVPHELM_HEADER_DIRS
  ${PROJECT_SOURCE_DIR}/src/helm ${PROJECT_SOURCE_DIR}/src/logic ${PROJECT_SOURCE_DIR}/src/util
  ${PROJECT_SOURCE_DIR}/src/geometry
  ${PROJECT_SOURCE_DIR}/lib_ivpbuild ${PROJECT_SOURCE_DIR}/lib_ivpcore)
set(IVPHELM_HEADERS "")
foreach(dir ${IVPHELM_HEADER_DIRS})
  file(GLOB headers CONFIGURE_DEPENDS ${dir}/*.h)
  list(APPEND IVPHELM_HEADERS ${headers})
endforeach()

# Build-tree package: headers straight from the sources.
set(IVPHELM_INCLUDE_DIRS "${IVPHELM_HEADER_DIRS}")
set(IVPHELM_LIBRARY "$<TARGET_FILE:ivphelm_sdk>")
configure_file(IvPHelmConfig.cmake.in ${CMAKE_BINARY_DIR}/IvPHelmConfig.cmake.gen @ONLY)
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/IvPHelmConfig.cmake
     INPUT ${CMAKE_BINARY_DIR}/IvPHelmConfig.cmake.gen)

# Installed package: paths relative to the config file's own folder (lib/cmake/IvPHelm).
set(IVPHELM_INCLUDE_DIRS "\${_ivphelm_prefix}/include/ivphelm")
set(IVPHELM_LIBRARY "\${_ivphelm_prefix}/lib/libivphelm.a")
configure_file(IvPHelmConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/install/IvPHelmConfig.cmake
               @ONLY)
install(TARGETS ivphelm_sdk ARCHIVE DESTINATION lib COMPONENT ivphelm_sdk)
install(FILES ${IVPHELM_HEADERS} DESTINATION include/ivphelm COMPONENT ivphelm_sdk)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/install/IvPHelmConfig.cmake
        DESTINATION lib/cmake/IvPHelm COMPONENT ivphelm_sdk)
