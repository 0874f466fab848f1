# Lock-step time (docs/lockstep.md): the clock's schedule, the mission-file settings, the
# protocol's value formats and the process clock.
moos_unit_test(test_lockstep_schedule SOURCES test_lockstep_schedule.cpp LIBS moos_lockstep
               LABELS "unit;lockstep")
moos_unit_test(test_lockstep_settings SOURCES test_lockstep_settings.cpp
               LIBS moos_lockstep moos_wire LABELS "unit;lockstep")
