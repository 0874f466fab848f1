foreach(unit ivp_domain ivp_box piece_grid pdmap ivp_function ivp_function_codec ivp_problem)
  moos_unit_test(test_${unit} SOURCES test_${unit}.cpp LIBS ivpcore LABELS unit)
  target_include_directories(test_${unit} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
