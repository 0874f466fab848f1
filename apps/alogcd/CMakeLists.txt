add_executable(alogcd main.cpp)
target_link_libraries(alogcd PRIVATE alog project_warnings)
