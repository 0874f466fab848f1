# pAntler launching stand-in apps (fake_moos_app) from a mission in a temporary folder.
add_executable(antler_fake_app fake_moos_app.cpp)
target_link_libraries(antler_fake_app PRIVATE project_warnings)
set_target_properties(antler_fake_app PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

moos_unit_test(test_pantler SOURCES test_pantler.cpp LIBS moos_test_support
               LABELS "integration;antler" TIMEOUT 120)
target_compile_definitions(test_pantler PRIVATE FAKE_MOOS_APP="$<TARGET_FILE:antler_fake_app>")
add_dependencies(test_pantler pAntler MOOSDB nsplug antler_fake_app)

moos_unit_test(test_pantler_distributed SOURCES test_pantler_distributed.cpp
               LIBS moos_test_support LABELS "integration;antler" TIMEOUT 120)
target_compile_definitions(test_pantler_distributed PRIVATE FAKE_MOOS_APP="$<TARGET_FILE:antler_fake_app>")
add_dependencies(test_pantler_distributed pAntler MOOSDB antler_fake_app)
