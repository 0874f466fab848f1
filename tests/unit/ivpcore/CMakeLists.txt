foreach(unit ivp_domain ivp_box piece_grid pdmap ivp_function ivp_function_codec)
  moos_unit_test(test_${unit} SOURCES test_${unit}.cpp LIBS ivpcore
                 INCLUDES ${CMAKE_CURRENT_SOURCE_DIR} LABELS unit)
endforeach()
# The solver against brute force on thousands of random problems: the brute force is test
# code, 2.5x slower at -O0.
moos_unit_test(test_ivp_problem SOURCES test_ivp_problem.cpp LIBS ivpcore OPTIMIZED
               INCLUDES ${CMAKE_CURRENT_SOURCE_DIR} LABELS unit)
# Every BHV_IPF in the original's fixture logs, decoded and written back.
moos_unit_test(test_ivp_function_fixture_logs SOURCES test_ivp_function_fixture_logs.cpp
               LIBS ivpcore moos_logger LABELS unit NEEDS_SHARED)
