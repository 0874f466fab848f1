# uTermCommand's table and prompt (src/termcommand).
moos_unit_test(test_termcommands SOURCES test_termcommands.cpp LIBS termcommand LABELS unit termcommand)
