add_executable(alogcat main.cpp)
target_link_libraries(alogcat PRIVATE alog project_warnings)
