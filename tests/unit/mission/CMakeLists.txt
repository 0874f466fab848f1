# Headless mission control (src/mission and the pAutoPoke, uMayFinish, pMissionEval and
# pMissionHash app classes through InProcessComms): no MOOSDB.
foreach(unit mission_flag macro_expander result_report mission_hash db_rw_summary)
  moos_unit_test(test_${unit} SOURCES test_${unit}.cpp LIBS mission_control
                 LABELS unit mission)
endforeach()
moos_unit_test(test_pautopoke_app SOURCES test_pautopoke_app.cpp LIBS pautopoke_app
               LABELS unit mission)
moos_unit_test(test_umayfinish_app SOURCES test_umayfinish_app.cpp LIBS umayfinish_app
               LABELS unit mission)
moos_unit_test(test_pmissioneval_app SOURCES test_pmissioneval_app.cpp LIBS pmissioneval_app
               LABELS unit mission)
moos_unit_test(test_pmissionhash_app SOURCES test_pmissionhash_app.cpp LIBS pmissionhash_app
               LABELS unit mission)
