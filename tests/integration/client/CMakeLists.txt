# The client library and the app framework against a real MOOSDB: each case starts its own
# DB on a kernel-chosen port. uClientTestApp is the small app that proves the framework.
add_executable(uClientTestApp ClientTestApp.cpp)
target_link_libraries(uClientTestApp PRIVATE moos_appcast project_warnings)

foreach(t test_client_pubsub test_client_reconnect test_client_wire test_app_lifecycle)
  moos_unit_test(${t} SOURCES ${t}.cpp LIBS moos_client moos_appcast moos_test_support
                 LABELS "integration;client" TIMEOUT 120)
  add_dependencies(${t} MOOSDB uClientTestApp)
endforeach()
