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
#                [INCLUDES <dirs...>] [DEPENDS <targets...>]
#                [TIMEOUT <s>] [LABELS <labels...>] [ENV <VAR=value...>])
# A Boost.Test test registered with CTest under its own name. A test that reads ../shared
# holds only cases that do (NEEDS_SHARED), so a clone without the folder still runs every
# other case. INCLUDES are include folders of its own, DEPENDS targets it runs (plugins,
# programs) that must be built first.
#
# The tests of one folder of tests/unit compile into one executable, unit_<folder>, from one
# generated translation unit (see _moos_write_unit_group): a cold build spent 366 s on 287
# unit test files compiled one by one, most of it the same precompiled header loaded and the
# same templates instantiated again. Each test's files sit in a test suite named after the
# test, which CTest runs with --run_test=<name>; a test's own anonymous namespace stays its
# own. An OPTIMIZED test, or one outside tests/unit, keeps an executable of its own.
function(moos_unit_test name)
  cmake_parse_arguments(T "NEEDS_SHARED;OPTIMIZED" "TIMEOUT"
                        "SOURCES;LIBS;LABELS;ENV;INCLUDES;DEPENDS" ${ARGN})
  set(test_args --color_output=no --log_level=warning)
  if(T_NEEDS_SHARED)
    list(APPEND test_args NEEDS_SHARED)
  endif()
  if(T_TIMEOUT)
    list(APPEND test_args TIMEOUT ${T_TIMEOUT})
  endif()
  file(RELATIVE_PATH folder ${CMAKE_SOURCE_DIR}/tests/unit ${CMAKE_CURRENT_SOURCE_DIR})
  if(T_OPTIMIZED OR folder MATCHES "^\\.\\.")
    set(optimized)
    if(T_OPTIMIZED)
      set(optimized OPTIMIZED)
    endif()
    moos_test_executable(${name} SOURCES ${T_SOURCES} LIBS ${T_LIBS} ${optimized})
    set(target ${name})
  else()
    string(REPLACE "/" "_" target "unit_${folder}")
    if(NOT TARGET ${target})
      set(source ${CMAKE_CURRENT_BINARY_DIR}/${target}.cpp)
      moos_test_executable(${target} SOURCES ${source})
      # A test file is a header of that unit to GCC, which then warns of every fixture in an
      # anonymous namespace (-Wsubobject-linkage): harmless, as each is included once.
      target_compile_options(${target} PRIVATE -Wno-subobject-linkage)
      # (A deferred call reads its variables when it runs: the values go in as text.)
      cmake_language(EVAL CODE
                     "cmake_language(DEFER CALL _moos_write_unit_group [[${target}]] [[${source}]])")
    endif()
    set(suite_files)
    foreach(file IN LISTS T_SOURCES)
      get_filename_component(file ${file} ABSOLUTE)
      file(READ ${file} text)
      if(text MATCHES "BOOST_[A-Z_]*TEST_CASE")
        list(APPEND suite_files ${file})
        # Its includes are read into the generated file: an edit re-runs CMake (1 s), so a
        # header it starts to include is still included at file scope, not in its suite.
        set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
        get_filename_component(dir ${file} DIRECTORY)
        # Its quoted includes, moved into the generated file, are found from its folder.
        target_include_directories(${target} PRIVATE ${dir})
      else()
        target_sources(${target} PRIVATE ${file})  # a helper of the test, compiled as it is
      endif()
    endforeach()
    set_property(TARGET ${target} APPEND PROPERTY MOOS_UNIT_SUITES ${name})
    set_property(TARGET ${target} PROPERTY MOOS_UNIT_FILES_${name} ${suite_files})
    list(PREPEND test_args --run_test=${name})
  endif()
  target_link_libraries(${target} PRIVATE ${T_LIBS})
  if(T_INCLUDES)
    target_include_directories(${target} PRIVATE ${T_INCLUDES})
  endif()
  if(T_DEPENDS)
    add_dependencies(${target} ${T_DEPENDS})
  endif()
  moos_add_test(${name} COMMAND ${target} ${test_args} LABELS ${T_LABELS} ENV ${T_ENV})
endfunction()

# Writes the translation unit of a folder's unit tests (run at the end of the folder's
# CMakeLists.txt): first every header the test files include at their top, so that each is
# parsed once, at file scope; then each test's files, included inside
# BOOST_AUTO_TEST_SUITE(<test>) (a test of several files gives each its own inner suite, so
# their anonymous namespaces stay apart). Rewritten only when it changes, so a configure
# run rebuilds nothing.
function(_moos_write_unit_group target source)
  get_property(suites TARGET ${target} PROPERTY MOOS_UNIT_SUITES)
  set(headers)
  set(body)
  foreach(suite IN LISTS suites)
    get_property(files TARGET ${target} PROPERTY MOOS_UNIT_FILES_${suite})
    list(LENGTH files count)
    string(APPEND body "BOOST_AUTO_TEST_SUITE(${suite})\n")
    foreach(file IN LISTS files)
      file(READ ${file} text)
      # The includes of its preamble (blank lines, // comments, #include and #pragma lines):
      # an #include further down may be inside a string (test_nsplug's missions).
      string(REGEX MATCH "^([ \t]*(//[^\n]*)?\n|#(include|pragma)[^\n]*\n)*" preamble "${text}")
      string(REGEX MATCHALL "#include[^\n]*" includes "${preamble}")
      list(APPEND headers ${includes})
      get_filename_component(stem ${file} NAME_WE)
      if(count GREATER 1)
        string(APPEND body "BOOST_AUTO_TEST_SUITE(${stem})\n#include \"${file}\"\nBOOST_AUTO_TEST_SUITE_END()\n")
      else()
        string(APPEND body "#include \"${file}\"\n")
      endif()
    endforeach()
    string(APPEND body "BOOST_AUTO_TEST_SUITE_END()\n")
  endforeach()
  list(REMOVE_DUPLICATES headers)
  list(JOIN headers "\n" headers)
  set(content "// Generated by moos_unit_test (cmake/ProjectTesting.cmake): the unit tests of\n")
  string(APPEND content "// ${CMAKE_CURRENT_SOURCE_DIR}, one test suite per test.\n")
  string(APPEND content "${headers}\n\n${body}")
  file(WRITE ${source}.new "${content}")
  configure_file(${source}.new ${source} COPYONLY)
endfunction()
