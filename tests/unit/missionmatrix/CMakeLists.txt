# pMissionMatrix's library (docs/pmissionmatrix.md): the plan, outcomes, the table, the
# progress line, and the runner on stand-in missions (shell scripts).
moos_unit_test(test_mission_matrix SOURCES test_mission_matrix.cpp LIBS missionmatrix
               LABELS "unit;matrix")
