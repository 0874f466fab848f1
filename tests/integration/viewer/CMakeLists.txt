# pMarineViewer in headless Chromium (Debian's `chromium`, scripts/setup.sh), driven over the
# DevTools protocol by HeadlessBrowser (tests only; Beast and JSON stay in its one TU).
add_library(headless_browser STATIC HeadlessBrowser.cpp)
target_include_directories(headless_browser PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(headless_browser PUBLIC moos_test_support PRIVATE Boost::headers Boost::json
                      project_warnings)

moos_unit_test(test_viewer_browser SOURCES test_viewer_browser.cpp
               LIBS headless_browser live_mission LABELS "integration;viewer" TIMEOUT 180)
add_dependencies(test_viewer_browser MOOSDB pMarineViewer pEchoVar)

# The realmcast pane with our pRealm (users guide 46.10.5-46.10.7).
moos_unit_test(test_viewer_realmcast SOURCES test_viewer_realmcast.cpp
               LIBS headless_browser live_mission LABELS "integration;viewer" TIMEOUT 180)
add_dependencies(test_viewer_realmcast MOOSDB pMarineViewer pEchoVar pRealm)
