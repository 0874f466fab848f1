add_executable(alogpare main.cpp)
target_link_libraries(alogpare PRIVATE alog project_warnings)
