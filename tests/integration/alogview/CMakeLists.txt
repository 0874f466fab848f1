# alogview's replay page in headless Chromium (tests/integration/viewer's HeadlessBrowser).
moos_unit_test(test_alogview_browser SOURCES test_alogview_browser.cpp
               LIBS headless_browser LABELS "integration;viewer" TIMEOUT 180)
target_include_directories(test_alogview_browser PRIVATE ${CMAKE_SOURCE_DIR}/tests/unit/alogview)
add_dependencies(test_alogview_browser alogview)
