# uMACView's page in headless Chromium (tests/integration/viewer's HeadlessBrowser).
moos_unit_test(test_umacview_browser SOURCES test_umacview_browser.cpp
               LIBS headless_browser live_mission LABELS "integration;viewer" TIMEOUT 120)
add_dependencies(test_umacview_browser MOOSDB uMACView pEchoVar)
