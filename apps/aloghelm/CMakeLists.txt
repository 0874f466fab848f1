add_executable(aloghelm main.cpp)
target_link_libraries(aloghelm PRIVATE alog project_warnings)
