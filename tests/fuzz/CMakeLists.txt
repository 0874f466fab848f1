# libFuzzer targets, built with clang++ -fsanitize=fuzzer,address when clang is available
# (the project itself builds with g++, so these are custom commands over the sources).
# CTest runs each for a short, fixed time from a seed corpus of the golden wire vectors.
find_program(CLANGXX clang++)
if(NOT CLANGXX)
  message(STATUS "clang++ not found: fuzz targets skipped")
  return()
endif()

# The DB core and what it links, taken from the libraries themselves so that a file added to
# one of them is fuzzed too (the clang build is outside the project's targets).
set(FUZZ_INCLUDES)
set(FUZZ_LIB_SOURCES)
foreach(lib moos_db_core moos_wire moos_lockstep moos_config moos_util)
  get_target_property(dir ${lib} SOURCE_DIR)
  get_target_property(sources ${lib} SOURCES)
  list(APPEND FUZZ_INCLUDES -I${dir})
  foreach(source ${sources})
    if(IS_ABSOLUTE ${source})
      list(APPEND FUZZ_LIB_SOURCES ${source})
    else()
      list(APPEND FUZZ_LIB_SOURCES ${dir}/${source})
    endif()
  endforeach()
endforeach()
# nsplug's command-line program is not what the DB reads of a mission file.
list(FILTER FUZZ_LIB_SOURCES EXCLUDE REGEX "/NsplugTool\\.cpp$")

set(FUZZ_CORPUS ${CMAKE_CURRENT_BINARY_DIR}/seed_corpus)
add_custom_command(OUTPUT ${FUZZ_CORPUS}/seed0000
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/make_seed_corpus.py
          ${MOOSIVP_SHARED_DIR}/spec/moos-wire-vectors ${FUZZ_CORPUS}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/make_seed_corpus.py
  COMMENT "Seed corpus from the wire vectors")

foreach(target fuzz_wire_codec fuzz_db_core)
  set(out ${CMAKE_BINARY_DIR}/tests/${target})
  add_custom_command(OUTPUT ${out}
    COMMAND ${CLANGXX} -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined ${FUZZ_INCLUDES}
            ${CMAKE_CURRENT_SOURCE_DIR}/${target}.cpp ${FUZZ_LIB_SOURCES} -o ${out}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${target}.cpp ${FUZZ_LIB_SOURCES}
    COMMENT "Building fuzz target ${target} with clang")
  add_custom_target(${target} ALL DEPENDS ${out} ${FUZZ_CORPUS}/seed0000)
  # A fresh working corpus per run keeps the seeds pristine and runs parallel-safe; crash
  # inputs are kept in this build folder.
  add_test(NAME ${target}_short
    COMMAND sh -c "d=$(mktemp -d) && cp ${FUZZ_CORPUS}/* $d/ && ${out} -max_total_time=20 -rss_limit_mb=2048 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/ $d; r=$?; rm -rf $d; exit $r")
  set_tests_properties(${target}_short PROPERTIES TIMEOUT 120 LABELS "fuzz")
endforeach()
