add_executable(pHelmIvP main.cpp HelmIvP.cpp)
target_link_libraries(pHelmIvP PRIVATE helm moos_appcast Threads::Threads project_warnings)
# Running the helm from this build tree should find this build's behaviors.
add_dependencies(pHelmIvP behaviors)
