moos_unit_test(test_thrust_map SOURCES test_thrust_map.cpp LIBS marine_sim LABELS unit sim)
moos_unit_test(test_marine_sim_model SOURCES test_marine_sim_model.cpp LIBS marine_sim LABELS unit sim)
moos_unit_test(test_external_drift SOURCES test_external_drift.cpp LIBS marine_sim LABELS unit sim)
