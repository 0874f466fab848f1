cmake_minimum_required(VERSION 3.25)
project(moosivp VERSION 0.1.0 LANGUAGES C CXX)

# The build type decides optimisation; Release keeps tests and benchmarks meaningful while
# staying quick to compile (-O2, no debug info).
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# gold (binutils) links our ~600 programs, plugins and libraries in about 60% of ld.bfd's
# time (0.26 s against 0.45 s for a test executable).
include(CheckLinkerFlag)
check_linker_flag(CXX "-fuse-ld=gold" MOOSIVP_HAVE_GOLD)
if(MOOSIVP_HAVE_GOLD)
  add_link_options(-fuse-ld=gold)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Every program lands in one bin/ folder so pAntler, tests and scripts find each other
# without installing.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

find_package(Threads REQUIRED)
find_package(Boost 1.81 CONFIG REQUIRED COMPONENTS unit_test_framework program_options filesystem json iostreams)

include(cmake/ProjectWarnings.cmake)
include(cmake/ProjectTesting.cmake)
include(cmake/ProjectPch.cmake)

enable_testing()

add_subdirectory(src)
add_subdirectory(lib_ivpcore)
add_subdirectory(lib_ivpbuild)
add_subdirectory(lib_behaviors)
add_subdirectory(apps)
add_subdirectory(missions)
add_subdirectory(tests)

moos_reuse_project_pch()
