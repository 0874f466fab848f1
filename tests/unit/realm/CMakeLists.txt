# pRealm's logic (src/realm), and the app through InProcessComms.
foreach(unit realm_cast realmcast_request community_shadow realm_report channel_summary
             realm_clients)
  moos_unit_test(test_${unit} SOURCES test_${unit}.cpp LIBS realm LABELS unit realm)
endforeach()
moos_unit_test(test_prealm_app SOURCES test_prealm_app.cpp LIBS prealm_app LABELS unit realm)
