moos_unit_test(test_logic_condition SOURCES test_logic_condition.cpp LIBS logic LABELS unit)
moos_unit_test(test_mode_match SOURCES test_mode_match.cpp LIBS logic LABELS unit)
# pMissionEval's and alogeval's logic sequence.
moos_unit_test(test_logic_sequence SOURCES test_logic_sequence.cpp LIBS logic LABELS unit mission)
