# pMarineViewer with 50 vehicles at 4 Hz and 2,000 shapes: its CPU, the page's frame rate and
# WebSocket bytes per second in headless Chromium, an OSMesa snapshot's time.
add_executable(bench_viewer bench_viewer.cpp)
target_link_libraries(bench_viewer PRIVATE headless_browser moos_test_support Threads::Threads
                                           project_warnings)
add_dependencies(bench_viewer MOOSDB pMarineViewer)
# A short smoke run keeps the benchmark working; the figures come from a full run.
moos_add_test(bench_viewer_quick COMMAND bench_viewer --quick TIMEOUT 120 LABELS bench viewer)
