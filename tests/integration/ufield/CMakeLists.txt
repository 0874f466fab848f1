# The uField apps as a fleet runs them: real MOOSDBs on free ports, the apps as processes.
# test_broker_handshake links two communities through ShareRelay (a stand-in for pShare that
# obeys the brokers' PSHARE_CMD requests) and through real pShares over a pShareHub.
moos_unit_test(test_broker_handshake SOURCES test_broker_handshake.cpp ShareRelay.cpp
               LIBS moos_test_support moos_client LABELS "integration;ufield" TIMEOUT 90)
add_dependencies(test_broker_handshake MOOSDB pHostInfo uFldShoreBroker uFldNodeBroker pShare
                 pShareHub)
moos_unit_test(test_node_comms_live SOURCES test_node_comms_live.cpp LIBS moos_test_support
               LABELS "integration;ufield" TIMEOUT 60)
add_dependencies(test_node_comms_live MOOSDB uFldNodeComms)
