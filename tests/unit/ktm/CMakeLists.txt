# ktm's logic (src/ktm): /proc reading, which processes make up a folder's runs, stopping.
foreach(unit ktm_process_table ktm_mission_run ktm_run_stopper)
  moos_unit_test(test_${unit} SOURCES test_${unit}.cpp LIBS ktm_lib LABELS unit ktm)
endforeach()
