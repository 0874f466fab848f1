# pShare end to end: real MOOSDBs, pShares and pShareHub over loopback, and in network
# namespaces when run as root (CI is): one with multicast on lo, or two joined by a veth
# pair. The helpers here (namespaces, communities, the hub) also serve tests/bench/share.
add_library(share_test_support STATIC ShareTestSupport.cpp)
target_include_directories(share_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(share_test_support PUBLIC moos_test_support PRIVATE project_warnings)

foreach(t tcpq udpm veth)
  moos_unit_test(test_share_${t} SOURCES test_share_${t}.cpp SharingChecks.cpp
                 LIBS share_test_support LABELS integration share TIMEOUT 120)
  add_dependencies(test_share_${t} MOOSDB pShare pShareHub)
endforeach()
