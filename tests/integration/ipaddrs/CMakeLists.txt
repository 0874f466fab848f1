# ipaddrs.sh as the mission scripts run it.
moos_unit_test(test_ipaddrs SOURCES test_ipaddrs.cpp LIBS moos_test_support
               LABELS "integration;ipaddrs" TIMEOUT 60)
