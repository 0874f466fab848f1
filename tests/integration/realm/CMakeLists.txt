# pRealm with a real MOOSDB and uProcessWatch, a wire client playing the viewer.
moos_unit_test(test_prealm SOURCES test_prealm.cpp LIBS moos_test_support realm
               LABELS "integration;realm" TIMEOUT 120)
add_dependencies(test_prealm MOOSDB uProcessWatch pRealm)
