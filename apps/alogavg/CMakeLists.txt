add_executable(alogavg main.cpp)
target_link_libraries(alogavg PRIVATE alog project_warnings)
