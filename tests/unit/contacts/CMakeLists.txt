# The contact pieces (src/contacts) and the plane geometry they add to src/geometry.
foreach(t relative_motion cpa_engine exclusion_filter contact_alert contact_manager
          collision_detector contact_flag)
  moos_unit_test(test_${t} SOURCES test_${t}.cpp LIBS contacts LABELS unit contacts)
endforeach()
