# uMAC's model and screens (src/appcastview), and the app through InProcessComms.
foreach(unit appcast_tree viewer_ids mac_keys viewer_requests mac_report realm_view)
  moos_unit_test(test_${unit} SOURCES test_${unit}.cpp LIBS appcast_view LABELS unit appcastview)
endforeach()
moos_unit_test(test_umac_app SOURCES test_umac_app.cpp LIBS umac_app LABELS unit appcastview)
moos_unit_test(test_umac_originals SOURCES test_umac_originals.cpp LIBS umac_app
               NEEDS_SHARED LABELS unit appcastview)
