add_executable(alogmhash main.cpp)
target_link_libraries(alogmhash PRIVATE alog project_warnings)
