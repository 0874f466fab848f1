# Not a CTest test (it writes a 1 GB file and takes a minute): build and run with
#   ninja -C build bench_alog_run
add_library(tiled_alog STATIC TiledAlog.cpp)
target_include_directories(tiled_alog PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tiled_alog PUBLIC alog PRIVATE project_warnings)
add_executable(write_tiled_alog write_tiled_alog.cpp)
target_link_libraries(write_tiled_alog PRIVATE tiled_alog project_warnings)
add_executable(bench_alog bench_alog.cpp)
target_link_libraries(bench_alog PRIVATE tiled_alog project_warnings)
add_custom_target(bench_alog_run
  COMMAND ${CMAKE_COMMAND} -E env MOOSIVP_BIN=${CMAKE_BINARY_DIR}/bin
          MOOSIVP_SHARED=${MOOSIVP_SHARED_DIR} $<TARGET_FILE:bench_alog>
  DEPENDS bench_alog aloggrep alogscan alogclip
  USES_TERMINAL)

# A 16 MB run keeps the benchmark itself working (label "bench", a few seconds).
moos_add_test(bench_alog_smoke COMMAND bench_alog 16 NEEDS_SHARED LABELS bench TIMEOUT 120)
add_dependencies(bench_alog aloggrep alogscan alogclip)
