# A helm with this build's behavior plugins, shared by the helm-level behavior tests.
add_library(behavior_test_helm STATIC BehaviorTestHelm.cpp)
target_include_directories(behavior_test_helm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(behavior_test_helm PUBLIC helm PRIVATE project_warnings)
