foreach(unit zaic_peak zaic_leq zaic_heq zaic_vector one_var_function aof build_utils
             domain_strings linear_fit of_reflector of_coupler guide_listings)
  moos_unit_test(test_${unit} SOURCES test_${unit}.cpp LIBS ivpbuild
                 INCLUDES ${CMAKE_CURRENT_SOURCE_DIR} LABELS unit)
endforeach()
