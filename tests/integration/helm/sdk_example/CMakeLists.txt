# A behavior built out of tree against the installed (or build-tree) behavior SDK, exactly
# as a user's own project would.
cmake_minimum_required(VERSION 3.16)
project(cruise_behavior CXX)
find_package(IvPHelm CONFIG REQUIRED)
add_library(BHV_Cruise MODULE BHV_Cruise.cpp)
target_link_libraries(BHV_Cruise PRIVATE IvPHelm::IvPHelm)
target_compile_options(BHV_Cruise PRIVATE -Wall -Wextra)
