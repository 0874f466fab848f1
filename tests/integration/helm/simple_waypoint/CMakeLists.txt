# The guide's SimpleWaypoint behavior (users guide ch. 13), built out of tree against the
# behavior SDK exactly as a user's own project would:
#   cmake -S . -B build -DIvPHelm_DIR=<moos-ivp build folder>   (or -DCMAKE_PREFIX_PATH=<install>)
#   cmake --build build        -> build/libBHV_SimpleWaypoint.so
cmake_minimum_required(VERSION 3.16)
project(simple_waypoint_behavior CXX)
find_package(IvPHelm CONFIG REQUIRED)
add_library(BHV_SimpleWaypoint MODULE BHV_SimpleWaypoint.cpp AOF_SimpleWaypoint.cpp)
target_link_libraries(BHV_SimpleWaypoint PRIVATE IvPHelm::IvPHelm)
