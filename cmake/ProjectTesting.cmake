# How tests are registered with CTest. Every test gets the same environment
# (MOOSIVP_BIN, MOOSIVP_SOURCE, MOOSIVP_SHARED), so a test finds the programs it runs, the
# project's own files and the shared fixtures the same way wherever it was built.
#
# MOOSIVP_SHARED_DIR is the folder of specs and real files of the original system that sits
# beside a checkout in CI (../shared). A clone without it still builds and tests: every test
# registered with NEEDS_SHARED then exits with SKIP_RETURN_CODE and says which folder is missing.
set(MOOSIVP_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH
    "Shared specs and fixtures of the original system (optional; tests that read it skip without it)")
set(MOOSIVP_TEST_ENV
    "MOOSIVP_BIN=${CMAKE_BINARY_DIR}/bin;MOOSIVP_SOURCE=${CMAKE_SOURCE_DIR};MOOSIVP_SHARED=${MOOSIVP_SHARED_DIR}")
set(MOOSIVP_SKIP_RETURN_CODE 77)

# Every Boost.Test executable links moos_test_main (its main(), tests/support/TestMain.cpp)
# and reuses one precompiled header (tests/support/TestPch.h), and its own sources compile
# at -O0: test code is compiled once and run for seconds, the code under test comes from
# the libraries at full optimisation. A test whose own code is the heavy part (a brute-force
# reference, say) asks for OPTIMIZED. Position-independent code stays off for these so the
# precompiled header matches every executable that reuses it (-fPIE vs -fPIC).
set(MOOSIVP_TEST_COMPILE_OPTIONS -O0)
add_library(moos_test_main STATIC ${CMAKE_SOURCE_DIR}/tests/support/TestMain.cpp)
target_link_libraries(moos_test_main PUBLIC Boost::unit_test_framework PRIVATE project_warnings)
target_compile_definitions(moos_test_main PUBLIC BOOST_TEST_DYN_LINK)
# The header-only helpers of tests/support (AppUnitTest.h...) for every test.
target_include_directories(moos_test_main PUBLIC ${CMAKE_SOURCE_DIR}/tests/support)
target_compile_options(moos_test_main PRIVATE ${MOOSIVP_TEST_COMPILE_OPTIONS})
set_target_properties(moos_test_main PROPERTIES POSITION_INDEPENDENT_CODE OFF)
target_precompile_headers(moos_test_main PRIVATE ${CMAKE_SOURCE_DIR}/tests/support/TestPch.h)

# Older name of the link interface above, for executables made by hand.
add_library(moos_boost_test INTERFACE)
target_link_libraries(moos_boost_test INTERFACE moos_test_main)

# moos_test_executable(<name> SOURCES <files...> [LIBS <targets...>] [OPTIMIZED])
function(moos_test_executable name)
  cmake_parse_arguments(T "OPTIMIZED" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} moos_test_main project_warnings)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests
                                           POSITION_INDEPENDENT_CODE OFF)
  if(NOT T_OPTIMIZED)
    target_compile_options(${name} PRIVATE ${MOOSIVP_TEST_COMPILE_OPTIONS})
    target_precompile_headers(${name} REUSE_FROM moos_test_main)
  endif()
endfunction()

# moos_add_test(<name> COMMAND <target-or-program> [args...] [NEEDS_SHARED]
#               [TIMEOUT <s>] [LABELS <labels...>] [ENV <VAR=value...>])
function(moos_add_test name)
  cmake_parse_arguments(T "NEEDS_SHARED" "TIMEOUT" "COMMAND;LABELS;ENV" ${ARGN})
  list(POP_FRONT T_COMMAND program)
  if(TARGET ${program})
    set(program $<TARGET_FILE:${program}>)
  endif()
  if(T_NEEDS_SHARED)
    add_test(NAME ${name} COMMAND ${CMAKE_SOURCE_DIR}/cmake/needs-shared.sh
             ${MOOSIVP_SHARED_DIR} ${program} ${T_COMMAND})
  else()
    add_test(NAME ${name} COMMAND ${program} ${T_COMMAND})
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT ${T_TIMEOUT} LABELS "${T_LABELS}"
    SKIP_RETURN_CODE ${MOOSIVP_SKIP_RETURN_CODE} ENVIRONMENT "${MOOSIVP_TEST_ENV};${T_ENV}")
endfunction()

# moos_unit_test(<name> SOURCES <files...> LIBS <targets...> [NEEDS_SHARED] [OPTIMIZED]
#                [TIMEOUT <s>] [LABELS <labels...>] [ENV <VAR=value...>])
# One Boost.Test executable per call, registered with CTest under its own name. A test
# executable that reads ../shared holds only cases that do (NEEDS_SHARED), so a clone without
# the folder still runs every other case.
function(moos_unit_test name)
  cmake_parse_arguments(T "NEEDS_SHARED;OPTIMIZED" "TIMEOUT" "SOURCES;LIBS;LABELS;ENV" ${ARGN})
  set(optimized)
  if(T_OPTIMIZED)
    set(optimized OPTIMIZED)
  endif()
  moos_test_executable(${name} SOURCES ${T_SOURCES} LIBS ${T_LIBS} ${optimized})
  set(shared_flag)
  if(T_NEEDS_SHARED)
    set(shared_flag NEEDS_SHARED)
  endif()
  set(timeout_arg)
  if(T_TIMEOUT)
    set(timeout_arg TIMEOUT ${T_TIMEOUT})
  endif()
  moos_add_test(${name} COMMAND ${name} --color_output=no --log_level=warning ${shared_flag}
                ${timeout_arg} LABELS ${T_LABELS} ENV ${T_ENV})
endfunction()
