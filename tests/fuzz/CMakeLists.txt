# libFuzzer targets, built with clang++ -fsanitize=fuzzer,address when clang is available
# (the project itself builds with g++, so these are custom commands over the sources).
# CTest runs each for a short, fixed time from a seed corpus of the golden wire vectors.
find_program(CLANGXX clang++)
if(NOT CLANGXX)
  message(STATUS "clang++ not found: fuzz targets skipped")
  return()
endif()

# The DB core and what it links, taken from the libraries themselves so that a file added to
# one of them is fuzzed too (the clang build is outside the project's targets). Each source
# is compiled once, to its own object (in parallel, with its header dependencies), and both
# fuzz targets link those objects: one clang command per target over all the sources took
# 37 s each, serially, on the critical path of a cold build.
set(FUZZ_FLAGS -std=c++20 -O1 -g)
set(FUZZ_INCLUDES)
set(FUZZ_LIB_SOURCES)
foreach(lib moos_db_core moos_wire moos_lockstep moos_config moos_util)
  get_target_property(dir ${lib} SOURCE_DIR)
  get_target_property(sources ${lib} SOURCES)
  list(APPEND FUZZ_INCLUDES -I${dir})
  foreach(source ${sources})
    if(NOT IS_ABSOLUTE ${source})
      set(source ${dir}/${source})
    endif()
    list(APPEND FUZZ_LIB_SOURCES ${source})
  endforeach()
endforeach()
# Headers listed as sources are not compiled; nsplug's command-line program is not what the
# DB reads of a mission file.
list(FILTER FUZZ_LIB_SOURCES INCLUDE REGEX "\\.cpp$")
list(FILTER FUZZ_LIB_SOURCES EXCLUDE REGEX "/NsplugTool\\.cpp$")

# Instrumented for coverage and the sanitizers, without libFuzzer's main (fuzzer-no-link):
# that comes with each target's own link.
set(FUZZ_OBJECTS)
foreach(source ${FUZZ_LIB_SOURCES})
  file(RELATIVE_PATH rel ${CMAKE_SOURCE_DIR} ${source})
  set(obj ${CMAKE_CURRENT_BINARY_DIR}/objects/${rel}.o)
  get_filename_component(obj_dir ${obj} DIRECTORY)
  file(MAKE_DIRECTORY ${obj_dir})
  add_custom_command(OUTPUT ${obj}
    COMMAND ${CLANGXX} ${FUZZ_FLAGS} -fsanitize=fuzzer-no-link,address,undefined
            ${FUZZ_INCLUDES} -MD -MF ${obj}.d -c ${source} -o ${obj}
    DEPENDS ${source}
    DEPFILE ${obj}.d
    COMMENT "Compiling ${rel} for the fuzz targets with clang")
  list(APPEND FUZZ_OBJECTS ${obj})
endforeach()

set(FUZZ_CORPUS ${CMAKE_CURRENT_BINARY_DIR}/seed_corpus)
add_custom_command(OUTPUT ${FUZZ_CORPUS}/seed0000
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/make_seed_corpus.py
          ${MOOSIVP_SHARED_DIR}/spec/moos-wire-vectors ${FUZZ_CORPUS}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/make_seed_corpus.py
  COMMENT "Seed corpus from the wire vectors")

foreach(target fuzz_wire_codec fuzz_db_core)
  set(out ${CMAKE_BINARY_DIR}/tests/${target})
  add_custom_command(OUTPUT ${out}
    COMMAND ${CLANGXX} ${FUZZ_FLAGS} -fsanitize=fuzzer,address,undefined ${FUZZ_INCLUDES}
            -MD -MF ${out}.d ${CMAKE_CURRENT_SOURCE_DIR}/${target}.cpp ${FUZZ_OBJECTS} -o ${out}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${target}.cpp ${FUZZ_OBJECTS}
    DEPFILE ${out}.d
    COMMENT "Building fuzz target ${target} with clang")
  add_custom_target(${target} ALL DEPENDS ${out} ${FUZZ_CORPUS}/seed0000)
  # A fresh working corpus per run keeps the seeds pristine and runs parallel-safe; crash
  # inputs are kept in this build folder.
  add_test(NAME ${target}_short
    COMMAND sh -c "d=$(mktemp -d) && cp ${FUZZ_CORPUS}/* $d/ && ${out} -max_total_time=20 -rss_limit_mb=2048 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/ $d; r=$?; rm -rf $d; exit $r")
  set_tests_properties(${target}_short PROPERTIES TIMEOUT 120 LABELS "fuzz")
endforeach()
