# src/web's page pieces the viewers share (pMarineViewer, alogview, uMACView).
moos_unit_test(test_web_page SOURCES test_page_view.cpp test_page_inbox.cpp test_viewer_page.cpp
                                       test_realm_pane.cpp
               LIBS web LABELS unit web)
