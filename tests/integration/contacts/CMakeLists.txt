# The contact managers and uFldCollisionDetect as a mission runs them: a real MOOSDB on a
# free port, the apps as processes, the helm, ownship and the other vehicles as wire clients.
moos_unit_test(test_contact_apps_live SOURCES test_contact_apps_live.cpp
               LIBS moos_test_support moos_util LABELS "integration;contacts" TIMEOUT 90)
add_dependencies(test_contact_apps_live MOOSDB pContactMgrV20 pBasicContactMgr
                 uFldCollisionDetect)
