# alogview on a generated 1 GB log (the Alpha fixture tiled): the time to its first frame,
# to the whole index, to a frame at the end, and a seek. Not a CTest test (it writes 1 GB):
#   ninja -C build bench_alogview_run
add_executable(bench_alogview bench_alogview.cpp)
target_link_libraries(bench_alogview PRIVATE alogview_lib tiled_alog project_warnings)
add_custom_target(bench_alogview_run
  COMMAND ${CMAKE_COMMAND} -E env MOOSIVP_BIN=${CMAKE_BINARY_DIR}/bin
          MOOSIVP_SHARED=${MOOSIVP_SHARED_DIR} $<TARGET_FILE:bench_alogview>
  DEPENDS bench_alogview alogview USES_TERMINAL)
# A 32 MB run keeps the benchmark itself working (label "bench").
moos_add_test(bench_alogview_smoke COMMAND bench_alogview 32 NEEDS_SHARED LABELS bench TIMEOUT 120)
add_dependencies(bench_alogview alogview)
